#include "io/RefinementDictionary.h"

#include "io/YamlDict.h"

#include "core/InputError.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace sph {

namespace {

// The largest maxLevel accepted: every level multiplies the particle count of its region by
// the stencil's daughter count (4-13), and levels are stored as int8.
constexpr int kMaxLevelLimit = 6;

RegionMotion readMotion(YamlDict& r, int dimension) {
    RegionMotion m;
    YamlDict d = r.subDict("motion");
    const auto type = d.requireChoice<RegionMotionType>(
        "type", {{"linear", RegionMotionType::linear}, {"sinusoidal", RegionMotionType::sinusoidal}});
    m.type = type;
    if (type == RegionMotionType::linear) {
        d.onlyKeys({"type", "velocity"});
        m.velocity = d.requireVector("velocity", dimension);
    } else {
        d.onlyKeys({"type", "amplitude", "frequency", "phase"});
        m.amplitude = d.requireVector("amplitude", dimension);
        m.frequency = d.requireNumber("frequency", Range::positive());
        m.phase = d.getNumber("phase", 0);
    }
    d.finish();
    return m;
}

} // namespace

std::optional<RefinementSettings> readRefinementDict(const std::filesystem::path& file, int dimension) {
    YamlDict d = YamlDict::load(file);
    d.onlyKeys({"enabled", "maxLevel", "regions", "splitting", "coalescing"});
    if (!d.getBool("enabled", true)) {
        d.allow("maxLevel");   // a switched-off dictionary may keep its settings
        d.allow("regions");
        d.allow("splitting");
        d.allow("coalescing");
        d.finish();
        return std::nullopt;
    }
    RefinementSettings s;
    s.maxLevel = d.requireInt("maxLevel", Range::closed(1, kMaxLevelLimit));

    if (!d.has("regions") || d.isNull("regions") || (d.isMap("regions") && d.subDict("regions").empty()))
        d.fail("regions", "expected at least one refinement region (name -> {box: {min, max}, level: N}) "
                          "when enabled: true");
    if (!d.isMap("regions"))
        d.fail("regions", "expected a mapping of refinement regions (name -> {box: {min, max}, level: N}), got " +
                              YamlDict::describeNode(d.node("regions")));
    YamlDict regions = d.subDict("regions");
    for (const auto& name : regions.keys()) {
        bool nameOk = !name.empty();
        for (char c : name)
            if (c == '/' || c == '\\' || std::isspace(static_cast<unsigned char>(c))) nameOk = false;
        if (!nameOk) regions.fail(name, "expected a region name without spaces or slashes");
        if (!regions.isMap(name))
            regions.fail(name, "expected {box: {min, max}, level: N}, got " +
                                   YamlDict::describeNode(regions.node(name)));
        YamlDict r = regions.subDict(name);
        r.onlyKeys({"box", "level", "motion", "distanceTo", "distance", "freeSurface", "band"});
        if (r.has("band") && !r.has("freeSurface")) r.fail("band", "only meaningful with freeSurface: true");
        RefinementRegion region;
        region.name = name;
        region.line = regions.lineOf(name);
        if (r.has("freeSurface")) {
            // the fluid within `band` of the free surface (adaptivity/FreeSurfaceDetection.h)
            if (!r.getBool("freeSurface", true))
                r.fail("freeSurface", "expected freeSurface: true (leave the region out to switch it off)");
            for (const char* k : {"box", "motion", "distanceTo", "distance"})
                if (r.has(k))
                    r.fail(k, "a freeSurface region is given by its band alone: no box, motion, distanceTo or distance");
            region.kind = "freeSurface";
            region.distance = r.requireNumber("band", Range::positive());
        } else if (r.has("distanceTo")) {
            // snappyHexMesh's refinementRegions mode distance: the fluid within `distance` of a
            // wall patch; the region follows the patch, so it has no box and no motion of its own.
            if (r.has("box")) r.fail("box", "a distanceTo region is defined by its patch and distance: no box");
            if (r.has("motion"))
                r.fail("motion", "a distanceTo region follows its patch: no motion of its own");
            region.kind = "distanceTo";
            region.target = r.requireString("distanceTo");
            if (region.target.empty()) r.fail("distanceTo", "expected the name of a wall patch (walls: in preProcessDict)");
            region.distance = r.requireNumber("distance", Range::positive());
        } else {
            if (r.has("distance"))
                r.fail("distance", "only meaningful with distanceTo (a box region is given by its box)");
            region.box = r.requireBox("box", dimension);
            if (r.has("motion")) region.motion = readMotion(r, dimension);
        }
        region.level = r.requireInt("level", Range::closed(1, s.maxLevel));
        r.finish();
        s.regions.push_back(region);
    }

    const std::vector<std::string> stencils =
        dimension == 2 ? std::vector<std::string>{"square", "hexagonal"} : std::vector<std::string>{"icosahedron", "cube"};
    s.stencil = stencils[0] == "square" ? "hexagonal" : "icosahedron";
    if (auto sp = d.optionalSubDict("splitting")) {
        sp->onlyKeys({"stencil", "eps", "alpha"});
        s.stencil = stencils[sp->choiceIndex("stencil", stencils, dimension == 2 ? 1 : 0)];
        // The density-error map covers eps, alpha in [0.3, 0.9]; outside it the optimal masses
        // can be negative (docs/variable-resolution.md).
        s.eps = sp->getNumber("eps", 0, Range::closed(0.3, 0.9));
        s.alpha = sp->getNumber("alpha", 0, Range::closed(0.3, 0.9));
        if (sp->has("eps") != sp->has("alpha"))
            sp->fail(sp->has("eps") ? "alpha" : "eps", "expected eps and alpha together (or neither: the "
                                                       "stencil's defaults)");
        sp->finish();
    }
    s.coalescing = d.getBool("coalescing", true);
    d.finish();
    return s;
}

void resolveRefinementTargets(RefinementSettings& s, const std::filesystem::path& file, const std::string& wallPatches,
                              const std::vector<std::string>& bodies) {
    struct Patch {
        std::string name;
        long long first = 0, count = 0;
    };
    std::vector<Patch> patches;
    {
        std::istringstream in(wallPatches);
        Patch p;
        double box[6];
        while (in >> p.name >> p.first >> p.count >> box[0] >> box[1] >> box[2] >> box[3] >> box[4] >> box[5])
            patches.push_back(p);
    }
    for (auto& r : s.regions) {
        if (r.kind != "distanceTo") continue;
        const std::string key = "regions." + r.name + ".distanceTo";
        auto it = std::find_if(patches.begin(), patches.end(), [&](const Patch& p) { return p.name == r.target; });
        if (it != patches.end()) {
            r.targetFirst = it->first;
            r.targetCount = it->count;
            continue;
        }
        std::string known;
        for (const auto& p : patches) known += (known.empty() ? "" : ", ") + p.name;
        if (std::find(bodies.begin(), bodies.end(), r.target) != bodies.end())
            throw InputError(file.string(), r.line, key,
                             "'" + r.target + "' is a body: distanceTo a body is not implemented in this version "
                             "(the state files carry no particle ids per body); expected a wall patch" +
                                 (known.empty() ? std::string() : ": one of " + known));
        throw InputError(file.string(), r.line, key,
                         "expected the name of a wall patch (walls: in system/preProcessDict)" +
                             (known.empty() ? std::string(", but the case has none (re-run sphPreProcess?)")
                                            : ": one of " + known) +
                             ", got '" + r.target + "'");
    }
}

} // namespace sph
