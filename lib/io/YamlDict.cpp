#include "io/YamlDict.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace sph {

namespace {

int markLine(const YAML::Node& n) {
    if (!n.IsDefined()) return 0;
    const int l = n.Mark().line;
    return l >= 0 ? l + 1 : 0;
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

// " (did you mean 'x'?)" for the closest candidate, or "" when nothing is close.
std::string suggestion(const std::string& got, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t bestD = std::string::npos;
    const std::string g = lower(got);
    for (const auto& c : candidates) {
        const std::size_t d = editDistance(g, lower(c));
        if (d < bestD) {
            bestD = d;
            best = c;
        }
    }
    if (best.empty()) return "";
    const std::size_t limit = std::max<std::size_t>(1, best.size() / 3);
    if (bestD > limit || bestD >= std::max(g.size(), best.size())) return "";
    return " (did you mean '" + best + "'?)";
}

std::string joinNames(const std::vector<std::string>& v, const char* sep) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i) s += sep;
        s += v[i];
    }
    return s;
}

std::string itemPrefix(const std::string& item) { return item.empty() ? "" : item + ": "; }

std::string vectorShape(int dimension) {
    return dimension == 2 ? "a 2-component vector [x, y] for a 2-D case"
                          : "a 3-component vector [x, y, z] for a 3-D case";
}

void checkDimension(int dimension) {
    if (dimension != 2 && dimension != 3)
        throw std::invalid_argument("YamlDict: dimension must be 2 or 3, got " +
                                    std::to_string(dimension));
}

} // namespace

// ------------------------------------------------------------------------------- Range
bool Range::contains(double v) const {
    if (loOpen ? !(v > lo) : !(v >= lo)) return false;
    if (hiOpen ? !(v < hi) : !(v <= hi)) return false;
    return true;
}

std::string Range::text() const {
    const bool hasLo = std::isfinite(lo), hasHi = std::isfinite(hi);
    if (hasLo && hasHi)
        return std::string("in ") + (loOpen ? "(" : "[") + formatNumber(lo) + ", " +
               formatNumber(hi) + (hiOpen ? ")" : "]");
    if (hasLo) return std::string(loOpen ? "> " : ">= ") + formatNumber(lo);
    if (hasHi) return std::string(hiOpen ? "< " : "<= ") + formatNumber(hi);
    return "";
}

std::string formatNumber(double v) {
    std::ostringstream s;
    s << std::setprecision(12) << v;
    return s.str();
}

std::string formatVector(const Vector3& v, int dimension) {
    std::string s = "[";
    for (int k = 0; k < dimension; ++k) {
        if (k) s += ", ";
        s += formatNumber(v[k]);
    }
    return s + "]";
}

// ---------------------------------------------------------------------------- loading
YamlDict YamlDict::load(const std::filesystem::path& file, bool allowEmpty) {
    const std::string name = file.string();
    std::error_code ec;
    const auto st = std::filesystem::status(file, ec);
    if (!std::filesystem::exists(st))
        throw InputError(name, 0, "", "file not found (expected a YAML dictionary here)");
    if (std::filesystem::is_directory(st))
        throw InputError(name, 0, "", "is a directory, expected a YAML dictionary file");
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        const int err = errno;
        throw InputError(name, 0, "",
                         std::string("cannot open the file for reading") +
                             (err ? std::string(": ") + std::strerror(err) : std::string()));
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad())
        throw InputError(name, 0, "", "cannot read the file (I/O error)");
    return parse(text.str(), name, allowEmpty);
}

YamlDict YamlDict::parse(const std::string& text, const std::string& fileName, bool allowEmpty) {
    std::vector<YAML::Node> docs;
    try {
        docs = YAML::LoadAll(text);
    } catch (const YAML::ParserException& e) {
        throw InputError(fileName, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                         "YAML syntax error: " + e.msg +
                             (e.mark.column >= 0 ? " (column " + std::to_string(e.mark.column + 1) + ")"
                                                 : std::string()));
    } catch (const YAML::Exception& e) {
        throw InputError(fileName, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                         "YAML error: " + e.msg);
    }
    for (std::size_t i = 1; i < docs.size(); ++i)
        if (!docs[i].IsNull())
            throw InputError(fileName, markLine(docs[i]), "",
                             "expected a single YAML document, found another one (remove the "
                             "'---' separator)");
    if (docs.empty() || docs[0].IsNull()) {
        if (allowEmpty) return YamlDict(YAML::Node(YAML::NodeType::Map), fileName, "", 0);
        throw InputError(fileName, 0, "",
                         "expected a mapping of 'key: value' entries, got an empty file");
    }
    if (!docs[0].IsMap())
        throw InputError(fileName, markLine(docs[0]), "",
                         "expected a mapping of 'key: value' entries at the top level, got " +
                             describeNode(docs[0]));
    return YamlDict(docs[0], fileName, "", markLine(docs[0]));
}

YamlDict::YamlDict(YAML::Node map, std::string file, std::string path, int line)
    : map_(std::move(map)), file_(std::move(file)), path_(std::move(path)), line_(line) {
    if (!map_.IsMap())
        throw InputError(file_, line_, path_.empty() ? "" : path_.substr(0, path_.size() - 1),
                         "expected a mapping, got " + describeNode(map_));
    for (auto it = map_.begin(); it != map_.end(); ++it) {
        const YAML::Node k = it->first;
        const int kl = markLine(k);
        if (!k.IsScalar() || k.Scalar().empty())
            throw InputError(file_, kl, path_, "expected a plain key name, got " + describeNode(k));
        const std::string key = k.Scalar();
        for (std::size_t i = 0; i < keys_.size(); ++i)
            if (keys_[i] == key)
                throw InputError(file_, kl, path_ + key,
                                 "duplicate key (first given at line " +
                                     std::to_string(keyLines_[i]) + ")");
        keys_.push_back(key);
        values_.push_back(it->second);
        keyLines_.push_back(kl);
    }
}

// ---------------------------------------------------------------------------- queries
const YAML::Node* YamlDict::find(const std::string& key) const {
    for (std::size_t i = 0; i < keys_.size(); ++i)
        if (keys_[i] == key) return &values_[i];
    return nullptr;
}

int YamlDict::lineOf(const std::string& key) const {
    for (std::size_t i = 0; i < keys_.size(); ++i)
        if (keys_[i] == key) return keyLines_[i] > 0 ? keyLines_[i] : line_;
    return line_;
}

bool YamlDict::has(const std::string& key) const { return find(key) != nullptr; }
bool YamlDict::isNull(const std::string& key) const {
    const auto* n = find(key);
    return n && n->IsNull();
}
bool YamlDict::isScalar(const std::string& key) const {
    const auto* n = find(key);
    return n && n->IsScalar();
}
bool YamlDict::isSequence(const std::string& key) const {
    const auto* n = find(key);
    return n && n->IsSequence();
}
bool YamlDict::isMap(const std::string& key) const {
    const auto* n = find(key);
    return n && n->IsMap();
}

void YamlDict::markKnown(const std::string& key) {
    if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
}
void YamlDict::allow(const std::string& key) { markKnown(key); }
void YamlDict::onlyKeys(const std::vector<std::string>& valid) {
    for (const auto& k : valid) markKnown(k);
    finish();
}

const YAML::Node& YamlDict::require(const std::string& key, const std::string& what) {
    markKnown(key);
    const auto* n = find(key);
    if (!n) throw InputError(file_, line_, path_ + key, "missing required key (expected " + what + ")");
    return *n;
}

YAML::Node YamlDict::node(const std::string& key) { return require(key, "a value"); }

void YamlDict::fail(const std::string& key, const std::string& expected) const {
    throw InputError(file_, lineOf(key), path_ + key, expected);
}

void YamlDict::failAt(const YAML::Node& n, const std::string& key,
                      const std::string& expected) const {
    const int l = markLine(n);
    throw InputError(file_, l > 0 ? l : lineOf(key), path_ + key, expected);
}

std::string YamlDict::describeNode(const YAML::Node& n) {
    if (!n.IsDefined() || n.IsNull()) return "nothing (an empty value)";
    if (n.IsScalar()) {
        if (n.Tag() == "!") return "the quoted string \"" + n.Scalar() + "\"";
        return "'" + n.Scalar() + "'";
    }
    if (n.IsSequence()) {
        if (n.size() == 0) return "an empty list";
        return "a list of " + std::to_string(n.size()) + (n.size() == 1 ? " item" : " items");
    }
    if (n.IsMap()) return "a mapping";
    return "an unknown YAML value";
}

// ---------------------------------------------------------------------------- numbers
double YamlDict::toNumber(const YAML::Node& n, const std::string& key, const Range& r,
                          bool integer, int line, const std::string& item) const {
    std::string what = integer ? "an integer" : "a number";
    const std::string rt = r.text();
    if (!rt.empty()) what += " " + rt;
    auto bad = [&](const std::string& got) -> double {
        throw InputError(file_, line > 0 ? line : lineOf(key), path_ + key,
                         itemPrefix(item) + "expected " + what + ", got " + got);
    };
    if (!n.IsScalar()) return bad(describeNode(n));
    if (n.Tag() == "!") return bad(describeNode(n) + " (write numbers without quotes)");
    double v = 0;
    if (!YAML::convert<double>::decode(n, v) || !std::isfinite(v)) return bad(describeNode(n));
    if (integer && (v != std::floor(v) || std::fabs(v) > 2147483647.0)) return bad(describeNode(n));
    if (!r.contains(v)) return bad(n.Scalar());
    return v;
}

double YamlDict::requireNumber(const std::string& key, const Range& r) {
    const auto& n = require(key, "a number" + (r.text().empty() ? "" : " " + r.text()));
    return toNumber(n, key, r, false, lineOf(key), "");
}

double YamlDict::getNumber(const std::string& key, double def, const Range& r) {
    markKnown(key);
    const auto* n = find(key);
    return n ? toNumber(*n, key, r, false, lineOf(key), "") : def;
}

int YamlDict::requireInt(const std::string& key, const Range& r) {
    const auto& n = require(key, "an integer" + (r.text().empty() ? "" : " " + r.text()));
    return static_cast<int>(toNumber(n, key, r, true, lineOf(key), ""));
}

int YamlDict::getInt(const std::string& key, int def, const Range& r) {
    markKnown(key);
    const auto* n = find(key);
    return n ? static_cast<int>(toNumber(*n, key, r, true, lineOf(key), "")) : def;
}

std::optional<double> YamlDict::numberOrKeyword(const std::string& key, const std::string& keyword,
                                                const Range& r, bool integer) {
    markKnown(key);
    const auto* n = find(key);
    if (!n) return std::nullopt;
    if (n->IsScalar() && n->Scalar() == keyword) return std::nullopt;
    std::string what = "'" + keyword + "' or " + (integer ? "an integer" : "a number");
    if (!r.text().empty()) what += " " + r.text();
    if (!n->IsScalar() || n->Tag() == "!")
        fail(key, "expected " + what + ", got " + describeNode(*n));
    double v = 0;
    if (!YAML::convert<double>::decode(*n, v) || !std::isfinite(v) ||
        (integer && v != std::floor(v)))
        fail(key, "expected " + what + ", got " + describeNode(*n) +
                      suggestion(n->Scalar(), {keyword}));
    if (!r.contains(v) || (integer && std::fabs(v) > 2147483647.0))
        fail(key, "expected " + what + ", got " + n->Scalar());
    return v;
}

// ---------------------------------------------------------------------------- strings
std::string YamlDict::requireString(const std::string& key) {
    const auto& n = require(key, "a name");
    if (!n.IsScalar()) fail(key, "expected a name, got " + describeNode(n));
    return n.Scalar();
}

std::string YamlDict::getString(const std::string& key, const std::string& def) {
    markKnown(key);
    return has(key) ? requireString(key) : def;
}

bool YamlDict::requireBool(const std::string& key) {
    const auto& n = require(key, "true or false");
    bool b = false;
    if (!n.IsScalar() || n.Tag() == "!" || !YAML::convert<bool>::decode(n, b))
        fail(key, "expected true or false, got " + describeNode(n));
    return b;
}

bool YamlDict::getBool(const std::string& key, bool def) {
    markKnown(key);
    return has(key) ? requireBool(key) : def;
}

std::size_t YamlDict::choiceIndex(const std::string& key, const std::vector<std::string>& names,
                                  std::optional<std::size_t> def) {
    const std::string what = "one of " + joinNames(names, " | ");
    markKnown(key);
    const auto* n = find(key);
    if (!n) {
        if (def) return *def;
        throw InputError(file_, line_, path_ + key, "missing required key (expected " + what + ")");
    }
    if (!n->IsScalar()) fail(key, "expected " + what + ", got " + describeNode(*n));
    const std::string& v = n->Scalar();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == v) return i;
    fail(key, "expected " + what + ", got '" + v + "'" + suggestion(v, names));
}

// ---------------------------------------------------------------------------- vectors
Vector3 YamlDict::toVector(const YAML::Node& n, const std::string& key, int dimension, int line,
                           const std::string& item) const {
    checkDimension(dimension);
    const int l = line > 0 ? line : lineOf(key);
    if (!n.IsSequence())
        throw InputError(file_, l, path_ + key,
                         itemPrefix(item) + "expected " + vectorShape(dimension) + ", got " +
                             describeNode(n));
    if (static_cast<int>(n.size()) != dimension)
        throw InputError(file_, l, path_ + key,
                         itemPrefix(item) + "expected " + vectorShape(dimension) + ", got " +
                             std::to_string(n.size()) +
                             (n.size() == 1 ? " component" : " components"));
    static const char* comp[] = {"x", "y", "z"};
    Vector3 v{0, 0, 0};
    for (int k = 0; k < dimension; ++k) {
        const int cl = markLine(n[k]);
        v[k] = toNumber(n[k], key, Range::any(), false, cl > 0 ? cl : l,
                        itemPrefix(item) + "component " + comp[k]);
    }
    return v;
}

Vector3 YamlDict::requireVector(const std::string& key, int dimension) {
    checkDimension(dimension);
    const auto& n = require(key, vectorShape(dimension));
    return toVector(n, key, dimension, lineOf(key), "");
}

Vector3 YamlDict::getVector(const std::string& key, int dimension, const Vector3& def) {
    checkDimension(dimension);
    markKnown(key);
    return has(key) ? requireVector(key, dimension) : def;
}

std::vector<Vector3> YamlDict::requireVectorList(const std::string& key, int dimension) {
    checkDimension(dimension);
    const std::string shape = dimension == 2 ? "[[x, y], ...]" : "[[x, y, z], ...]";
    const std::string what =
        "a non-empty list of " + std::to_string(dimension) + "-component vectors " + shape;
    const auto& n = require(key, what);
    if (!n.IsSequence() || n.size() == 0) fail(key, "expected " + what + ", got " + describeNode(n));
    std::vector<Vector3> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
        const YAML::Node e = n[i];
        if (e.IsScalar())
            failAt(e, key,
                   "expected " + what + ", got a list of numbers (write " +
                       (dimension == 2 ? std::string("[[x, y]]") : std::string("[[x, y, z]]")) +
                       " for a single point)");
        out.push_back(toVector(e, key, dimension, markLine(e), "item " + std::to_string(i + 1)));
    }
    return out;
}

// ------------------------------------------------------------------------------ lists
std::vector<std::string> YamlDict::toStringList(const YAML::Node& n, const std::string& key,
                                                const std::vector<std::string>& allowed,
                                                bool allowScalar) {
    const std::string what = allowed.empty()
                                 ? std::string("a non-empty list of names [a, b, ...]")
                                 : "a non-empty list of names from [" + joinNames(allowed, ", ") + "]";
    std::vector<YAML::Node> items;
    if (n.IsScalar() && allowScalar) {
        items.push_back(n);
    } else if (n.IsSequence() && n.size() > 0) {
        for (std::size_t i = 0; i < n.size(); ++i) items.push_back(n[i]);
    } else {
        fail(key, "expected " + what + ", got " + describeNode(n));
    }
    std::vector<std::string> out;
    for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string label = items.size() > 1 || n.IsSequence()
                                      ? "item " + std::to_string(i + 1) + ": "
                                      : std::string();
        const YAML::Node& e = items[i];
        if (!e.IsScalar() || e.Scalar().empty())
            failAt(e, key, label + "expected a name, got " + describeNode(e));
        const std::string& s = e.Scalar();
        if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end())
            failAt(e, key, label + "expected one of " + joinNames(allowed, " | ") + ", got '" + s +
                               "'" + suggestion(s, allowed));
        if (std::find(out.begin(), out.end(), s) != out.end())
            failAt(e, key, label + "'" + s + "' is listed twice");
        out.push_back(s);
    }
    return out;
}

std::vector<std::string> YamlDict::requireStringList(const std::string& key,
                                                     const std::vector<std::string>& allowed,
                                                     bool allowScalar) {
    const auto& n = require(key, "a non-empty list of names");
    return toStringList(n, key, allowed, allowScalar);
}

std::vector<std::string> YamlDict::getStringList(const std::string& key,
                                                 const std::vector<std::string>& def,
                                                 const std::vector<std::string>& allowed,
                                                 bool allowScalar) {
    markKnown(key);
    const auto* n = find(key);
    return n ? toStringList(*n, key, allowed, allowScalar) : def;
}

// ------------------------------------------------------------------------------ boxes
Box YamlDict::requireBox(const std::string& key, int dimension) {
    checkDimension(dimension);
    YamlDict b = subDict(key);
    Box box;
    box.min = b.requireVector("min", dimension);
    box.max = b.requireVector("max", dimension);
    b.finish();
    static const char* comp[] = {"x", "y", "z"};
    for (int k = 0; k < dimension; ++k)
        if (!(box.min[k] < box.max[k]))
            fail(key, std::string("expected min < max in every component, got min ") +
                          formatVector(box.min, dimension) + " and max " +
                          formatVector(box.max, dimension) + " (" + comp[k] + ": " +
                          formatNumber(box.min[k]) + " is not < " + formatNumber(box.max[k]) + ")");
    return box;
}

// ---------------------------------------------------------------------- sub-dictionaries
YamlDict YamlDict::subDict(const std::string& key) {
    const auto& n = require(key, "a mapping {key: value, ...}");
    if (!n.IsMap()) fail(key, "expected a mapping {key: value, ...}, got " + describeNode(n));
    return YamlDict(n, file_, path_ + key + ".", lineOf(key));
}

std::optional<YamlDict> YamlDict::optionalSubDict(const std::string& key, bool nullIsEmpty) {
    markKnown(key);
    const auto* n = find(key);
    if (!n) return std::nullopt;
    if (n->IsNull() && nullIsEmpty)
        return YamlDict(YAML::Node(YAML::NodeType::Map), file_, path_ + key + ".", lineOf(key));
    return subDict(key);
}

void YamlDict::finish() const {
    for (std::size_t i = 0; i < keys_.size(); ++i) {
        if (std::find(known_.begin(), known_.end(), keys_[i]) != known_.end()) continue;
        std::string msg = "unknown key";
        if (known_.empty())
            msg += "; no keys are expected here";
        else
            msg += "; valid keys here: " + joinNames(known_, ", ") + suggestion(keys_[i], known_);
        throw InputError(file_, keyLines_[i] > 0 ? keyLines_[i] : line_, path_ + keys_[i], msg);
    }
}

} // namespace sph
