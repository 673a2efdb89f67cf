#include "io/RefinementDictionary.h"

#include "io/YamlDict.h"

#include <cctype>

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
        for (const char* k : {"distanceTo", "freeSurface"})
            if (r.has(k))
                r.fail(k, std::string("refinement regions of kind '") + k +
                              "' are not implemented in this version of sphSuite: use a box region "
                              "(optionally with a motion)");
        if (r.has("distance") || r.has("band"))
            r.fail(r.has("distance") ? "distance" : "band",
                   "only meaningful with distanceTo / freeSurface, which this version does not implement");
        RefinementRegion region;
        region.name = name;
        region.line = regions.lineOf(name);
        region.box = r.requireBox("box", dimension);
        region.level = r.requireInt("level", Range::closed(1, s.maxLevel));
        if (r.has("motion")) region.motion = readMotion(r, dimension);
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

} // namespace sph
