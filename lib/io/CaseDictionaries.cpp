// Readers of the case dictionaries (DESIGN.md section 2, docs/dictionaries.md). Every reader
// validates the whole dictionary before returning and never writes anything.

#include "io/CaseDictionaries.h"

#include "io/YamlDict.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace sph {

namespace fs = std::filesystem;

namespace {

void checkDimension(int dimension, const char* who) {
    if (dimension != 2 && dimension != 3)
        throw std::invalid_argument(std::string(who) + ": dimension must be 2 or 3, got " +
                                    std::to_string(dimension));
}

// The case directory of a dictionary: <case>/system/x or <case>/constant/x -> <case>.
fs::path caseDirOf(const fs::path& file) {
    const fs::path parent = file.parent_path();
    const std::string pn = parent.filename().string();
    if (pn == "system" || pn == "constant") return parent.parent_path();
    return parent;
}

// A mapping of user-named entries (walls, fluid, functions). Required: absent is an error,
// an empty value is an empty mapping.
YamlDict entries(YamlDict& d, const std::string& key, bool required, const std::string& what) {
    if (!d.has(key)) {
        if (required) d.node(key);   // throws "missing required key"
        d.allow(key);
        return YamlDict(YAML::Node(YAML::NodeType::Map), d.file(), d.path(key) + ".", d.line());
    }
    if (d.isNull(key)) return *d.optionalSubDict(key, true);
    if (!d.isMap(key))
        d.fail(key, "expected a mapping of " + what + ", got " +
                        YamlDict::describeNode(d.node(key)));
    return d.subDict(key);
}

// Names of entries become folder names (postProcessing/<name>) and patch names.
void checkEntryName(const YamlDict& d, const std::string& name) {
    bool ok = !name.empty() && name != "." && name != "..";
    for (char c : name)
        if (c == '/' || c == '\\' || std::isspace(static_cast<unsigned char>(c))) ok = false;
    if (!ok)
        d.fail(name, "expected a name without spaces or slashes (it names an output folder "
                     "or patch)");
}

unsigned faceBits(const std::string& f, int dimension) {
    if (f == "left" || f == "xMin") return faceXMin;
    if (f == "right" || f == "xMax") return faceXMax;
    if (f == "yMin") return faceYMin;
    if (f == "yMax") return faceYMax;
    if (f == "zMin") return faceZMin;
    if (f == "zMax") return faceZMax;
    if (dimension == 2) {
        if (f == "bottom") return faceYMin;
        if (f == "top") return faceYMax;
    } else {
        if (f == "front") return faceYMin;
        if (f == "back") return faceYMax;
        if (f == "bottom") return faceZMin;
        if (f == "top") return faceZMax;
    }
    return 0;
}

std::vector<std::string> faceNames(int dimension) {
    if (dimension == 2) return {"left", "right", "bottom", "top", "xMin", "xMax", "yMin", "yMax"};
    return {"left", "right", "front", "back", "bottom", "top",
            "xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};
}

std::string lowerExt(const std::string& file) {
    std::string e = fs::path(file).extension().string();
    for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

// A surface geometry entry `stl: file` (or obj/off). Returns the file, checked to exist.
std::string surfaceFile(YamlDict& d, const std::string& key, const fs::path& caseDir) {
    const std::string file = d.requireString(key);
    if (file.empty()) d.fail(key, "expected a surface file path relative to the case");
    if (lowerExt(file) != "." + key)
        d.fail(key, "expected a ." + key + " file for '" + key + ":', got '" + file + "'");
    const fs::path p = fs::path(file).is_absolute() ? fs::path(file) : caseDir / file;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
        d.fail(key, "expected an existing surface file, '" + p.string() + "' not found");
    return file;
}

// Exactly one geometry key of `allowed` must be present; returns it.
std::string oneGeometry(YamlDict& parent, const std::string& name, YamlDict& e,
                        const std::vector<std::string>& allowed) {
    std::string found;
    for (const auto& k : e.keys()) {
        if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) continue;
        if (!found.empty())
            e.fail(k, "expected exactly one geometry per entry, got both '" + found + "' and '" +
                          k + "'");
        found = k;
    }
    if (found.empty()) {
        std::string list;
        for (std::size_t i = 0; i < allowed.size(); ++i)
            list += (i ? (i + 1 == allowed.size() ? " or " : ", ") : "") + allowed[i];
        parent.fail(name, "expected a geometry: one of " + list);
    }
    return found;
}

} // namespace

// ===================================================================== controlDict
ControlSettings readControlDict(const fs::path& file, int dimension) {
    checkDimension(dimension, "readControlDict");
    YamlDict d = YamlDict::load(file);
    d.onlyKeys({"application", "startFrom", "startTime", "endTime", "deltaT", "maxCo",
                "writeControl", "writeInterval", "writeFormat", "purgeWrite", "threads",
                "stabilityGuard", "functions"});
    ControlSettings c;
    c.application = d.getString("application", c.application);
    if (c.application.empty()) d.fail("application", "expected a program name, got nothing");
    c.startFrom = d.getChoice<StartFrom>(
        "startFrom", {{"startTime", StartFrom::startTime}, {"latestTime", StartFrom::latestTime}},
        c.startFrom);
    c.startTime = d.getNumber("startTime", c.startTime);
    c.endTime = d.requireNumber("endTime");
    if (!(c.endTime > c.startTime))
        d.fail("endTime", "expected a number > startTime (" + formatNumber(c.startTime) +
                              "), got " + formatNumber(c.endTime));
    if (auto dt = d.numberOrKeyword("deltaT", "auto", Range::positive())) {
        c.deltaTAuto = false;
        c.deltaT = *dt;
    }
    c.maxCo = d.getNumber("maxCo", c.maxCo, Range::leftOpen(0, 1));
    c.writeControl = d.getChoice<WriteControl>(
        "writeControl",
        {{"adjustableRunTime", WriteControl::adjustableRunTime},
         {"runTime", WriteControl::runTime},
         {"timeStep", WriteControl::timeStep}},
        c.writeControl);
    c.writeInterval = d.requireNumber("writeInterval", Range::positive());
    if (c.writeControl == WriteControl::timeStep &&
        (c.writeInterval != std::floor(c.writeInterval) || c.writeInterval > 2147483647.0))
        d.fail("writeInterval",
               "expected a positive integer number of time steps (writeControl is timeStep), "
               "got " + formatNumber(c.writeInterval));
    const auto formats = d.getStringList("writeFormat", {"vtk", "hdf5"}, {"vtk", "hdf5"});
    c.writeVtk = std::find(formats.begin(), formats.end(), "vtk") != formats.end();
    c.writeHdf5 = std::find(formats.begin(), formats.end(), "hdf5") != formats.end();
    c.purgeWrite = d.getInt("purgeWrite", c.purgeWrite, Range::nonNegative());
    if (auto t = d.numberOrKeyword("threads", "auto", Range::atLeast(1), true))
        c.threads = static_cast<int>(*t);

    if (auto g = d.optionalSubDict("stabilityGuard")) {
        g->onlyKeys({"rhoMinRatio", "rhoMaxRatio", "minDeltaTRatio"});
        c.guard.rhoMinRatio = g->getNumber("rhoMinRatio", c.guard.rhoMinRatio, Range::open(0, 1));
        c.guard.rhoMaxRatio = g->getNumber("rhoMaxRatio", c.guard.rhoMaxRatio, Range::greaterThan(1));
        c.guard.minDeltaTRatio =
            g->getNumber("minDeltaTRatio", c.guard.minDeltaTRatio, Range::open(0, 1));
        g->finish();
    }

    YamlDict fns = entries(d, "functions", false, "function name -> {type: probes|waterHeight|surgeFront|forces, ...}");
    for (const auto& name : fns.keys()) {
        checkEntryName(fns, name);
        YamlDict f = fns.subDict(name);
        FunctionObjectSpec s;
        s.name = name;
        s.line = fns.lineOf(name);
        static const std::vector<std::string> types = {"probes", "waterHeight", "surgeFront", "forces"};
        s.type = types[f.choiceIndex("type", types, std::nullopt)];
        if (s.type == "probes") {
            f.onlyKeys({"type", "fields", "probeLocations", "sampleInterval"});
            s.fields = f.requireStringList("fields", {"p", "U", "rho", "h", "level"});
            s.locations = f.requireVectorList("probeLocations", dimension);
        } else if (s.type == "waterHeight") {
            f.onlyKeys({"type", "locations", "sampleInterval"});
            s.locations = f.requireVectorList("locations", dimension);
        } else if (s.type == "surgeFront") {
            f.onlyKeys({"type", "sampleInterval"});
        } else {
            f.onlyKeys({"type", "patches", "CofR", "sampleInterval"});
            s.patches = f.requireStringList("patches");
            s.CofR = f.getVector("CofR", dimension, s.CofR);
        }
        s.sampleInterval = f.getNumber("sampleInterval", 0, Range::nonNegative());
        f.finish();
        c.functions.push_back(std::move(s));
    }
    fns.finish();
    d.finish();
    return c;
}

// ============================================================== physicalProperties
PhysicalProperties readPhysicalProperties(const fs::path& file) {
    YamlDict d = YamlDict::load(file);
    d.onlyKeys({"dimension", "rho0", "gravity", "equationOfState", "viscosity"});
    PhysicalProperties p;
    p.dimension = d.requireInt("dimension");
    if (p.dimension != 2 && p.dimension != 3)
        d.fail("dimension", "expected 2 or 3, got " + std::to_string(p.dimension));
    p.rho0 = d.requireNumber("rho0", Range::positive());
    p.gravity = d.requireVector("gravity", p.dimension);

    if (auto e = d.optionalSubDict("equationOfState", false)) {
        e->onlyKeys({"type", "gamma", "c0", "coefSound"});
        auto& eos = p.equationOfState;
        static const std::vector<std::string> types = {"tait"};
        eos.type = types[e->choiceIndex("type", types, 0)];
        eos.gamma = e->getNumber("gamma", eos.gamma, Range::greaterThan(1));
        if (auto c0 = e->numberOrKeyword("c0", "auto", Range::positive())) {
            eos.c0Auto = false;
            eos.c0 = *c0;
        }
        eos.coefSound = e->getNumber("coefSound", eos.coefSound, Range::positive());
        e->finish();
    }

    if (auto v = d.optionalSubDict("viscosity", false)) {
        v->onlyKeys({"type", "alpha", "nu"});
        auto& vis = p.viscosity;
        vis.type = v->getChoice<ViscosityType>(
            "type", {{"artificial", ViscosityType::artificial}, {"laminar", ViscosityType::laminar}},
            vis.type);
        if (vis.type == ViscosityType::artificial) {
            if (v->has("nu"))
                v->fail("nu", "'nu' is only valid with type: laminar; artificial viscosity "
                              "takes alpha (type here is artificial" +
                                  std::string(v->has("type") ? ")" : ", the default)"));
            vis.alpha = v->getNumber("alpha", vis.alpha, Range::nonNegative());
        } else {
            if (v->has("alpha"))
                v->fail("alpha", "'alpha' is only valid with type: artificial; laminar "
                                 "viscosity takes nu");
            vis.nu = v->getNumber("nu", vis.nu, Range::positive());
        }
        v->finish();
    }
    d.finish();
    return p;
}

// ====================================================================== sphSchemes
Schemes readSchemes(const fs::path& file) {
    Schemes s;
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(file, ec))) return s;   // absent file: all defaults
    YamlDict d = YamlDict::load(file, true);
    d.onlyKeys({"kernel", "hOverDp", "boundary", "densityDiffusion", "timeScheme"});
    s.kernel = d.getChoice<KernelType>("kernel",
                                       {{"wendlandC2", KernelType::wendlandC2},
                                        {"cubicSpline", KernelType::cubicSpline},
                                        {"quinticSpline", KernelType::quinticSpline}},
                                       s.kernel);
    s.hOverDp = d.getNumber("hOverDp", s.hOverDp, Range::closed(0.5, 5));
    s.boundary = d.getChoice<BoundaryType>("boundary",
                                           {{"dbc", BoundaryType::dbc},
                                            {"lust", BoundaryType::lust},
                                            {"integral", BoundaryType::integral}},
                                           s.boundary);
    // LUST and INTEGRAL are names of the contract (DESIGN.md) that this version does not
    // implement yet: refuse them rather than silently run DBC.
    if (s.boundary != BoundaryType::dbc)
        d.fail("boundary", "'" + toString(s.boundary) +
                               "' is not implemented in this version of sphSuite (only dbc is); use boundary: dbc");
    const std::vector<std::pair<std::string, DensityDiffusionType>> dd = {
        {"none", DensityDiffusionType::none},
        {"molteni", DensityDiffusionType::molteni},
        {"fourtakas", DensityDiffusionType::fourtakas}};
    if (d.isMap("densityDiffusion")) {
        YamlDict m = d.subDict("densityDiffusion");
        m.onlyKeys({"type", "delta"});
        s.densityDiffusion = m.getChoice<DensityDiffusionType>("type", dd, s.densityDiffusion);
        if (s.densityDiffusion == DensityDiffusionType::none && m.has("delta"))
            m.fail("delta", "'delta' is not used with type: none (remove it, or choose molteni "
                            "or fourtakas)");
        s.delta = m.getNumber("delta", s.delta, Range::closed(0, 1));
        m.finish();
    } else if (d.has("densityDiffusion") && !d.isScalar("densityDiffusion")) {
        d.fail("densityDiffusion",
               "expected one of none | molteni | fourtakas, or {type: ..., delta: ...}, got " +
                   YamlDict::describeNode(d.node("densityDiffusion")));
    } else {
        s.densityDiffusion = d.getChoice<DensityDiffusionType>("densityDiffusion", dd,
                                                               s.densityDiffusion);
    }
    s.timeScheme = d.getChoice<TimeScheme>(
        "timeScheme", {{"symplectic", TimeScheme::symplectic}, {"verlet", TimeScheme::verlet}},
        s.timeScheme);
    d.finish();
    return s;
}

// =================================================================== preProcessDict
PreProcessSettings readPreProcessDict(const fs::path& file, int dimension) {
    checkDimension(dimension, "readPreProcessDict");
    YamlDict d = YamlDict::load(file);
    d.onlyKeys({"dp", "domain", "walls", "fluid", "bodies", "motions"});
    const fs::path caseDir = caseDirOf(file);

    // Not implemented in this version: refuse them rather than silently ignoring them.
    auto unsupported = [&](const std::string& key, const std::string& what) {
        if (!d.has(key)) return;
        const YAML::Node n = d.node(key);
        if (n.IsNull() || ((n.IsMap() || n.IsSequence()) && n.size() == 0)) return;
        d.fail(key, what + " not supported yet: this version of sphSuite does not implement '" +
                        key + "' (remove the entries or leave '" + key + "' empty)");
    };
    unsupported("bodies", "floating and moving bodies are");
    unsupported("motions", "prescribed motions are");

    PreProcessSettings s;
    s.dp = d.requireNumber("dp", Range::positive());
    if (d.has("domain")) {
        s.domain = d.requireBox("domain", dimension);
        s.domainGiven = true;
    }

    YamlDict walls = entries(d, "walls", true, "wall name -> {box: {min, max}, open: ...} or {stl: file}");
    for (const auto& name : walls.keys()) {
        checkEntryName(walls, name);
        YamlDict w = walls.subDict(name);
        w.onlyKeys({"box", "open", "stl", "obj", "off"});
        WallSpec spec;
        spec.name = name;
        spec.line = walls.lineOf(name);
        const std::string g = oneGeometry(walls, name, w, {"box", "stl", "obj", "off"});
        if (g == "box") {
            spec.kind = "box";
            spec.box = w.requireBox("box", dimension);
            if (w.has("open")) {
                if (w.isSequence("open") && w.node("open").size() == 0) {
                    spec.openFaces = 0;
                } else {
                    if (dimension == 2) {   // front/back/zMin/zMax: say why they are wrong
                        const YAML::Node o = w.node("open");
                        std::vector<YAML::Node> items;
                        if (o.IsSequence())
                            for (std::size_t i = 0; i < o.size(); ++i) items.push_back(o[i]);
                        else
                            items.push_back(o);
                        for (const auto& it : items)
                            if (it.IsScalar() && faceBits(it.Scalar(), 3) != 0 &&
                                faceBits(it.Scalar(), 2) == 0)
                                w.failAt(it, "open",
                                         "'" + it.Scalar() + "' is a face of a 3-D box; a 2-D box "
                                         "has left, right, bottom, top (or xMin, xMax, yMin, yMax)");
                    }
                    for (const auto& f : w.requireStringList("open", faceNames(dimension)))
                        spec.openFaces |= faceBits(f, dimension);
                }
            }
        } else {
            if (w.has("open"))
                w.fail("open", "'open' is only valid with a box wall, not with '" + g + "'");
            spec.kind = "stl";   // any surface file; the format follows the file's extension
            spec.file = surfaceFile(w, g, caseDir);
        }
        w.finish();
        s.walls.push_back(std::move(spec));
    }
    walls.finish();
    if (s.walls.empty() && !s.domainGiven)
        d.fail("walls", "expected at least one wall (or give 'domain' for a case without walls)");

    YamlDict fluid = entries(d, "fluid", true, "region name -> {box: {min, max}} or {fillBelow: level} or {stl: file}");
    for (const auto& name : fluid.keys()) {
        checkEntryName(fluid, name);
        YamlDict f = fluid.subDict(name);
        f.onlyKeys({"box", "fillBelow", "stl", "obj", "off"});
        FluidSpec spec;
        spec.name = name;
        spec.line = fluid.lineOf(name);
        const std::string g = oneGeometry(fluid, name, f, {"box", "fillBelow", "stl", "obj", "off"});
        if (g == "box") {
            spec.kind = "box";
            spec.box = f.requireBox("box", dimension);
        } else if (g == "fillBelow") {
            spec.kind = "fillBelow";
            spec.level = f.requireNumber("fillBelow");
        } else {
            spec.kind = "stl";
            spec.file = surfaceFile(f, g, caseDir);
        }
        f.finish();
        s.fluids.push_back(std::move(spec));
    }
    fluid.finish();
    if (s.fluids.empty()) d.fail("fluid", "expected at least one fluid region");
    d.finish();
    return s;
}

// ========================================================================= readCase
CaseSettings readCase(const fs::path& caseDir, bool withControl, bool withPreProcess) {
    std::error_code ec;
    if (!fs::is_directory(caseDir, ec))
        throw InputError(caseDir.string(), 0, "", "case directory not found");
    CaseSettings c;
    c.caseDir = caseDir;
    c.physics = readPhysicalProperties(caseDir / "constant" / "physicalProperties");
    const int dim = c.physics.dimension;
    c.hasControl = withControl;
    if (withControl) c.control = readControlDict(caseDir / "system" / "controlDict", dim);
    c.schemes = readSchemes(caseDir / "system" / "sphSchemes");
    if (withPreProcess) c.preProcess = readPreProcessDict(caseDir / "system" / "preProcessDict", dim);
    // Variable resolution (system/refinementDict) is not implemented yet: a case that asks
    // for it is refused; an absent file or `enabled: false` means uniform resolution.
    const fs::path refinement = caseDir / "system" / "refinementDict";
    if (fs::exists(refinement, ec)) {
        YamlDict r = YamlDict::load(refinement);
        if (r.getBool("enabled", true))
            r.fail("enabled", "variable resolution is not implemented in this version of sphSuite: "
                              "set enabled: false or remove system/refinementDict");
    }
    return c;
}

// ========================================================================= describe
namespace {

struct Lines {
    std::ostringstream out;
    void section(const std::string& s) { out << s << "\n"; }
    void key(const std::string& k, const std::string& v, bool isDefault = false, int indent = 4) {
        std::string pad(indent, ' ');
        std::string kk = k;
        if (kk.size() < 18) kk.resize(18, ' ');
        out << pad << kk << " " << v << (isDefault ? "   (default)" : "") << "\n";
    }
};

std::string list(const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s + "]";
}

std::string vectors(const std::vector<Vector3>& v, int dim) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + formatVector(v[i], dim);
    return s + "]";
}

std::string box(const Box& b, int dim) {
    return "{min: " + formatVector(b.min, dim) + ", max: " + formatVector(b.max, dim) + "}";
}

std::string faces(unsigned bits, int dim) {
    std::vector<std::string> f;
    if (bits & faceXMin) f.push_back("left");
    if (bits & faceXMax) f.push_back("right");
    if (dim == 2) {
        if (bits & faceYMin) f.push_back("bottom");
        if (bits & faceYMax) f.push_back("top");
    } else {
        if (bits & faceYMin) f.push_back("front");
        if (bits & faceYMax) f.push_back("back");
        if (bits & faceZMin) f.push_back("bottom");
        if (bits & faceZMax) f.push_back("top");
    }
    return list(f);
}

} // namespace

std::string describe(const CaseSettings& cs) {
    Lines L;
    const int dim = cs.physics.dimension == 3 ? 3 : 2;
    const PhysicalProperties dp;
    const ControlSettings dc;
    const Schemes ds;

    L.section("Case: " + cs.caseDir.string());

    const auto& p = cs.physics;
    L.section("constant/physicalProperties");
    L.key("dimension", std::to_string(p.dimension));
    L.key("rho0", formatNumber(p.rho0));
    L.key("gravity", formatVector(p.gravity, dim));
    const auto& e = p.equationOfState;
    const bool eosDefault = e.type == dp.equationOfState.type && e.gamma == dp.equationOfState.gamma &&
                            e.c0Auto && e.coefSound == dp.equationOfState.coefSound;
    L.key("equationOfState",
          "{type: " + e.type + ", gamma: " + formatNumber(e.gamma) +
              ", c0: " + (e.c0Auto ? std::string("auto") : formatNumber(e.c0)) +
              ", coefSound: " + formatNumber(e.coefSound) + "}",
          eosDefault);
    const auto& v = p.viscosity;
    if (v.type == ViscosityType::artificial)
        L.key("viscosity", "{type: artificial, alpha: " + formatNumber(v.alpha) + "}",
              v.alpha == dp.viscosity.alpha);
    else
        L.key("viscosity", "{type: laminar, nu: " + formatNumber(v.nu) + "}");

    if (cs.hasControl) {
        const auto& c = cs.control;
        L.section("system/controlDict");
        L.key("application", c.application, c.application == dc.application);
        L.key("startFrom", toString(c.startFrom), c.startFrom == dc.startFrom);
        L.key("startTime", formatNumber(c.startTime), c.startTime == dc.startTime);
        L.key("endTime", formatNumber(c.endTime));
        L.key("deltaT", c.deltaTAuto ? "auto" : formatNumber(c.deltaT), c.deltaTAuto);
        L.key("maxCo", formatNumber(c.maxCo), c.maxCo == dc.maxCo);
        L.key("writeControl", toString(c.writeControl), c.writeControl == dc.writeControl);
        L.key("writeInterval", formatNumber(c.writeInterval) +
                                   (c.writeControl == WriteControl::timeStep ? " steps" : " s"));
        std::vector<std::string> fmt;
        if (c.writeVtk) fmt.push_back("vtk");
        if (c.writeHdf5) fmt.push_back("hdf5");
        L.key("writeFormat", list(fmt), c.writeVtk && c.writeHdf5);
        L.key("purgeWrite", std::to_string(c.purgeWrite) + (c.purgeWrite == 0 ? " (keep all)" : ""),
              c.purgeWrite == dc.purgeWrite);
        L.key("threads", c.threads == 0 ? "auto" : std::to_string(c.threads), c.threads == 0);
        L.key("stabilityGuard",
              "{rhoMinRatio: " + formatNumber(c.guard.rhoMinRatio) +
                  ", rhoMaxRatio: " + formatNumber(c.guard.rhoMaxRatio) +
                  ", minDeltaTRatio: " + formatNumber(c.guard.minDeltaTRatio) + "}",
              c.guard.rhoMinRatio == dc.guard.rhoMinRatio &&
                  c.guard.rhoMaxRatio == dc.guard.rhoMaxRatio &&
                  c.guard.minDeltaTRatio == dc.guard.minDeltaTRatio);
        if (c.functions.empty()) {
            L.key("functions", "none", true);
        } else {
            L.key("functions", std::to_string(c.functions.size()));
            for (const auto& f : c.functions) {
                std::string s = "{type: " + f.type;
                if (f.type == "probes")
                    s += ", fields: " + list(f.fields) + ", probeLocations: " + vectors(f.locations, dim);
                else if (f.type == "waterHeight")
                    s += ", locations: " + vectors(f.locations, dim);
                else if (f.type == "surgeFront")
                    ;
                else
                    s += ", patches: " + list(f.patches) + ", CofR: " + formatVector(f.CofR, dim);
                s += ", sampleInterval: " + formatNumber(f.sampleInterval) + "}";
                L.key(f.name, s, false, 8);
            }
        }
    }

    const auto& s = cs.schemes;
    L.section("system/sphSchemes");
    L.key("kernel", toString(s.kernel), s.kernel == ds.kernel);
    L.key("hOverDp", formatNumber(s.hOverDp), s.hOverDp == ds.hOverDp);
    L.key("boundary", toString(s.boundary), s.boundary == ds.boundary);
    if (s.densityDiffusion == DensityDiffusionType::none)
        L.key("densityDiffusion", "{type: none}");
    else
        L.key("densityDiffusion",
              "{type: " + toString(s.densityDiffusion) + ", delta: " + formatNumber(s.delta) + "}",
              s.densityDiffusion == ds.densityDiffusion && s.delta == ds.delta);
    L.key("timeScheme", toString(s.timeScheme), s.timeScheme == ds.timeScheme);

    if (cs.preProcess) {
        const auto& pp = *cs.preProcess;
        L.section("system/preProcessDict");
        L.key("dp", formatNumber(pp.dp));
        if (pp.domainGiven)
            L.key("domain", box(pp.domain, dim));
        else
            L.key("domain", "walls' bounding box grown by the kernel support", true);
        L.key("walls", std::to_string(pp.walls.size()));
        for (const auto& w : pp.walls) {
            if (w.kind == "box")
                L.key(w.name, "{box: " + box(w.box, dim) + ", open: " + faces(w.openFaces, dim) + "}",
                      false, 8);
            else
                L.key(w.name, "{surface: " + w.file + "}", false, 8);
        }
        L.key("fluid", std::to_string(pp.fluids.size()));
        for (const auto& f : pp.fluids) {
            if (f.kind == "box")
                L.key(f.name, "{box: " + box(f.box, dim) + "}", false, 8);
            else if (f.kind == "fillBelow")
                L.key(f.name, "{fillBelow: " + formatNumber(f.level) + "}", false, 8);
            else
                L.key(f.name, "{surface: " + f.file + "}", false, 8);
        }
    }
    return L.out.str();
}

} // namespace sph
