// The -dict reader of sphPostProcess. It reads YAML through io's YamlDict (the one validating
// reader of the suite), so its messages look exactly like those of the case dictionaries.
#include "functions/FunctionDictionary.h"

#include "io/CaseDictionaries.h"
#include "io/YamlDict.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <system_error>

namespace sph {

namespace fs = std::filesystem;

namespace {

void checkName(const YamlDict& d, const std::string& name) {
    bool ok = !name.empty() && name != "." && name != "..";
    for (char c : name)
        if (c == '/' || c == '\\' || std::isspace(static_cast<unsigned char>(c))) ok = false;
    if (!ok) d.fail(name, "expected a name without spaces or slashes (it names an output folder)");
}

} // namespace

std::vector<FunctionDefinition> readFunctionDict(const fs::path& file, int dimension, const fs::path& caseDir) {
    YamlDict top = YamlDict::load(file);
    std::optional<YamlDict> wrapped;
    if (top.has("functions") && top.isMap("functions")) {
        top.onlyKeys({"functions"});
        wrapped = top.subDict("functions");
    }
    YamlDict& fns = wrapped ? *wrapped : top;
    std::vector<FunctionDefinition> out;
    for (const auto& name : fns.keys()) {
        checkName(fns, name);
        if (!fns.isMap(name))
            fns.fail(name, "expected a mapping {type: probes|waterHeight|surgeFront, ...}, got " +
                               YamlDict::describeNode(fns.node(name)));
        YamlDict f = fns.subDict(name);
        FunctionDefinition def;
        auto& s = def.spec;
        s.name = name;
        s.line = fns.lineOf(name);
        static const std::vector<std::string> types = {"probes", "waterHeight", "surgeFront", "forces"};
        s.type = types[f.choiceIndex("type", types, std::nullopt)];
        if (s.type == "probes") {
            f.onlyKeys({"type", "fields", "probeLocations", "sampleInterval", "reference"});
            s.fields = f.requireStringList("fields", {"p", "U", "rho", "h", "level"});
            s.locations = f.requireVectorList("probeLocations", dimension);
        } else if (s.type == "waterHeight") {
            f.onlyKeys({"type", "locations", "sampleInterval", "reference"});
            s.locations = f.requireVectorList("locations", dimension);
        } else if (s.type == "surgeFront") {
            f.onlyKeys({"type", "sampleInterval", "reference"});
        } else {
            f.onlyKeys({"type", "patches", "CofR", "sampleInterval", "reference"});
            s.patches = f.requireStringList("patches");
            s.CofR = f.getVector("CofR", dimension, s.CofR);
        }
        s.sampleInterval = f.getNumber("sampleInterval", 0, Range::nonNegative());
        if (f.has("reference")) readFunctionReference(f, s, caseDir);
        else f.allow("reference");
        f.finish();
        out.push_back(std::move(def));
    }
    fns.finish();
    if (wrapped) top.finish();
    return out;
}

std::vector<int> parseColumnList(const std::string& text) {
    std::vector<int> cols;
    std::string cur;
    auto flush = [&]() {
        if (cur.empty()) return;
        if (!std::all_of(cur.begin(), cur.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
            throw std::invalid_argument("'" + cur + "' is not a column number");
        cols.push_back(std::stoi(cur));
        cur.clear();
    };
    for (char c : text) {
        if (c == ',' || c == ' ') flush();
        else cur += c;
    }
    flush();
    if (cols.size() < 2) throw std::invalid_argument("expected at least two column numbers (time, value), got '" + text + "'");
    return cols;
}

} // namespace sph
