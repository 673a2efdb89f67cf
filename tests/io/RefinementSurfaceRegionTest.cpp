// Surface regions and distanceTo a body in system/refinementDict (io/RefinementDictionary.h,
// geometry/SurfaceRegionMask.h): `{stl|obj|off: <file relative to the case>, level, distance?,
// motion?}` in 3-D, `{polygon: [[x, y], ...], level, distance?, motion?}` in 2-D; distanceTo
// names a wall patch or a body. Every kind of bad input is an InputError naming the file, the
// region's line and the key, with a message that says what was expected.
#include "core/InputError.h"
#include "geometry/SurfaceRegionMask.h"
#include "geometry/Tessellation.h"
#include "io/CaseDictionaries.h"
#include "io/RefinementDictionary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sph;

namespace {

struct TempCase {
    fs::path dir;
    TempCase() {
        static int n = 0;
        dir = fs::temp_directory_path() / ("sph-refine-surface-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
        fs::remove_all(dir);
        fs::create_directories(dir / "system");
        fs::create_directories(dir / "constant" / "triSurface");
    }
    ~TempCase() { fs::remove_all(dir); }
    fs::path dict(const std::string& regionLine) const {
        const fs::path f = dir / "system" / "refinementDict";
        std::ofstream(f) << "maxLevel: 2\n"   // 1
                            "regions:\n"      // 2
                         << regionLine << "\n";   // 3
        return f;
    }
};

// A cube's ASCII STL; drop > 0 leaves out that many triangles (an open surface).
void writeCube(const fs::path& file, int drop = 0) {
    auto s = geometry::tessellateBox({0, 0, 0}, {0.1, 0.1, 0.1}, 0.05, false, 0, "cube");
    s.triangles.resize(s.triangles.size() - std::size_t(drop));
    std::ofstream out(file);
    out << "solid cube\n";
    for (const auto& t : s.triangles) {
        out << " facet normal 0 0 0\n  outer loop\n";
        for (auto i : t) out << "   vertex " << s.points[i][0] << ' ' << s.points[i][1] << ' ' << s.points[i][2] << "\n";
        out << "  endloop\n endfacet\n";
    }
    out << "endsolid cube\n";
}

void expectInputError(const std::function<void()>& f, const fs::path& file, int line, const std::string& key,
                      const std::string& says, const std::string& what) {
    try {
        f();
        ADD_FAILURE() << what << ": accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), file.string()) << what;
        EXPECT_EQ(e.line(), line) << what << ": " << e.what();
        EXPECT_EQ(e.key(), key) << what << ": " << e.what();
        EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << what << ": " << e.what();
    }
}

} // namespace

TEST(RefinementSurfaceRegion, ReadsStlAndPolygonRegions) {
    TempCase c;
    writeCube(c.dir / "constant/triSurface/zone.stl");
    const auto f = c.dict("  zone: {stl: constant/triSurface/zone.stl, level: 2, distance: 0.02,\n"
                          "         motion: {type: linear, velocity: [0.1, 0, 0]}}");
    auto s = readRefinementDict(f, 3);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->regions.size(), 1u);
    const auto& r = s->regions[0];
    EXPECT_EQ(r.kind, "surface");
    EXPECT_EQ(r.surfaceKey, "stl");
    EXPECT_EQ(r.surfaceFile, "constant/triSurface/zone.stl");
    EXPECT_EQ(r.distance, 0.02);
    EXPECT_EQ(r.level, 2);
    EXPECT_EQ(r.line, 3);
    EXPECT_EQ(r.motion.type, RegionMotionType::linear);
    // the grid: the signed distance at a node is the exact one (float precision): the node
    // nearest the cube's centre, inside, is min over faces of its distance to them deep
    std::vector<std::string> notes;
    geometry::buildSurfaceRegionMasks(*s, f, c.dir, 3, 0.005, 0.026, notes);
    ASSERT_TRUE(s->regions[0].mask);
    const RegionMask& m = *s->regions[0].mask;
    EXPECT_EQ(m.reach, 0.02 + 0.026);   // distance + margin
    Vec<3> node;
    double deep = 1e300;
    for (int a = 0; a < 3; ++a) {
        node[a] = m.origin[a] + std::round((0.05 - m.origin[a]) / m.spacing) * m.spacing;
        deep = std::min({deep, node[a], 0.1 - node[a]});
    }
    EXPECT_NEAR(m.signedDistance<3>(node), -deep, 1e-7);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("signed-distance grid"), std::string::npos);

    const auto g = c.dict("  patch: {polygon: [[0, 0], [1, 0], [1, 1], [0, 0]], level: 1}");
    auto p = readRefinementDict(g, 2);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->regions[0].kind, "surface");
    EXPECT_EQ(p->regions[0].surfaceKey, "polygon");
    EXPECT_EQ(p->regions[0].polygon.size(), 3u);   // the repeated first point dropped
    EXPECT_EQ(p->regions[0].distance, 0);
}

TEST(RefinementSurfaceRegion, BadDictionaryInputNamesFileLineAndKey) {
    TempCase c;
    writeCube(c.dir / "constant/triSurface/zone.stl");
    struct Bad {
        const char* what;
        std::string line;
        int dimension;
        std::string key;
        std::string says;
    };
    const std::vector<Bad> bad = {
        {"missing file", "  zone: {stl: constant/triSurface/none.stl, level: 1}", 3, "regions.zone.stl", "not found"},
        {"wrong extension", "  zone: {stl: constant/triSurface/zone.obj, level: 1}", 3, "regions.zone.stl", ".stl file"},
        {"surface file in 2-D", "  zone: {stl: constant/triSurface/zone.stl, level: 1}", 2, "regions.zone.stl", "is 3-D"},
        {"polygon in 3-D", "  zone: {polygon: [[0, 0], [1, 0], [0, 1]], level: 1}", 3, "regions.zone.polygon",
         "polygon region is 2-D"},
        {"two shapes", "  zone: {stl: constant/triSurface/zone.stl, off: constant/triSurface/zone.off, level: 1}", 3,
         "regions.zone.off", "one shape per region"},
        {"box and surface", "  zone: {stl: constant/triSurface/zone.stl, box: {min: [0, 0, 0], max: [1, 1, 1]}, level: 1}",
         3, "regions.zone.box", "no box"},
        {"negative distance", "  zone: {stl: constant/triSurface/zone.stl, distance: -0.1, level: 1}", 3,
         "regions.zone.distance", ">= 0"},
        {"two-point polygon", "  zone: {polygon: [[0, 0], [1, 0]], level: 1}", 2, "regions.zone.polygon", "at least 3"},
        {"distanceTo with a surface", "  zone: {distanceTo: tank, distance: 0.1, stl: constant/triSurface/zone.stl, level: 1}",
         3, "regions.zone.stl", "no stl"},
    };
    for (const auto& b : bad) {
        const auto f = c.dict(b.line);
        expectInputError([&] { readRefinementDict(f, b.dimension); }, f, 3, b.key, b.says, b.what);
    }
}

// What only the surface itself can tell: read when the solver builds the grid, with the same
// file, line and key.
TEST(RefinementSurfaceRegion, BadSurfacesAreRefusedWhenTheGridIsBuilt) {
    TempCase c;
    writeCube(c.dir / "constant/triSurface/open.stl", 1);
    {
        const auto f = c.dict("  zone: {stl: constant/triSurface/open.stl, level: 1}");
        auto s = readRefinementDict(f, 3);   // exists, right extension: read
        ASSERT_TRUE(s);
        std::vector<std::string> notes;
        expectInputError([&] { geometry::buildSurfaceRegionMasks(*s, f, c.dir, 3, 0.005, 0.026, notes); }, f, 3,
                         "regions.zone.stl", "closed surface", "open surface");
        EXPECT_FALSE(s->regions[0].mask);
    }
    for (const auto& [poly, says] : std::vector<std::pair<std::string, std::string>>{
             {"[[0, 0], [2, 2], [2, 0], [0, 1]]", "simple polygon"},   // a bow tie
             {"[[0, 0], [1, 1], [2, 2]]", "collinear"},
             {"[[0, 0], [1, 0], [1, 0], [0, 1]]", "repeated"}}) {
        const auto f = c.dict("  zone: {polygon: " + poly + ", level: 1}");
        auto s = readRefinementDict(f, 2);
        ASSERT_TRUE(s);
        std::vector<std::string> notes;
        expectInputError([&] { geometry::buildSurfaceRegionMasks(*s, f, c.dir, 2, 0.005, 0.026, notes); }, f, 3,
                         "regions.zone.polygon", says, poly);
    }
}

// distanceTo a body: bound to its id range from the state string bodyPatches with the surface
// gap; a name that is neither a wall patch nor a body lists both; a body of preProcessDict the
// state does not carry asks for sphPreProcess.
TEST(RefinementSurfaceRegion, DistanceToABodyResolvesAgainstBodyPatches) {
    TempCase c;
    const auto f = c.dict("  wake: {distanceTo: cylinder, distance: 0.2, level: 1}");
    auto s = readRefinementDict(f, 2);
    ASSERT_TRUE(s);
    const std::string walls = "tank 0 1236 0 0 0 4 4 0 ";
    const std::string bodies = "cylinder 5000 314 float 5314 20 ";
    auto b = *s;
    resolveRefinementTargets(b, f, walls, {"cylinder", "float"}, bodies, 0.005);
    EXPECT_EQ(b.regions[0].targetFirst, 5000);
    EXPECT_EQ(b.regions[0].targetCount, 314);
    EXPECT_EQ(b.regions[0].surfaceGap, 0.005);
    auto w = *s;   // a wall patch keeps no gap (its offsets put the points on the surface)
    w.regions[0].target = "tank";
    resolveRefinementTargets(w, f, walls, {"cylinder", "float"}, bodies, 0.005);
    EXPECT_EQ(w.regions[0].targetFirst, 0);
    EXPECT_EQ(w.regions[0].surfaceGap, 0);
    auto u = *s;
    u.regions[0].target = "nowhere";
    expectInputError([&] { resolveRefinementTargets(u, f, walls, {"cylinder", "float"}, bodies, 0.005); }, f, 3,
                     "regions.wake.distanceTo", "one of tank, cylinder, float", "unknown name");
    auto m = *s;
    expectInputError([&] { resolveRefinementTargets(m, f, walls, {"cylinder"}, "", 0.005); }, f, 3,
                     "regions.wake.distanceTo", "re-run sphPreProcess", "body without ids");
}

// scale / rotate / translate of a surface region: read with preProcessDict's reader
// (io/ShapeTransformKeys.h) into the region's transform, defaults the identity.
TEST(RefinementSurfaceRegion, ReadsTheTransformOfASurfaceRegion) {
    TempCase c;
    writeCube(c.dir / "constant/triSurface/zone.stl");
    const auto f = c.dict("  zone: {stl: constant/triSurface/zone.stl, level: 1, scale: 2,\n"
                          "         rotate: {axis: [0, 1, 0], angle: 30}, translate: [0.1, 0.2, 0.3]}");
    auto s = readRefinementDict(f, 3);
    ASSERT_TRUE(s);
    const ShapeSpec& t = s->regions[0].transform;
    EXPECT_EQ(t.scale, 2);
    EXPECT_EQ(t.rotateAxis, (Vector3{0, 1, 0}));
    EXPECT_EQ(t.rotateAngle, 30);
    EXPECT_EQ(t.translate, (Vector3{0.1, 0.2, 0.3}));
    const auto g = c.dict("  zone: {stl: constant/triSurface/zone.stl, level: 1}");
    auto u = readRefinementDict(g, 3);
    ASSERT_TRUE(u);
    EXPECT_EQ(u->regions[0].transform.scale, 1);
    EXPECT_EQ(u->regions[0].transform.rotateAngle, 0);
    EXPECT_EQ(u->regions[0].transform.translate, (Vector3{0, 0, 0}));
    // 2-D polygon: rotation about z, axis left out; a clockwise axis [0, 0, -1] is kept
    const auto h = c.dict("  patch: {polygon: [[0, 0], [1, 0], [0, 1]], level: 1, rotate: {axis: [0, 0, -1], angle: 15},\n"
                          "          translate: [1, 2]}");
    auto p = readRefinementDict(h, 2);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->regions[0].transform.rotateAxis, (Vector3{0, 0, -1}));
    EXPECT_EQ(p->regions[0].transform.translate, (Vector3{1, 2, 0}));
}

// Bad transform input: one InputError naming the file, the line of the offending key and the
// key, with preProcessDict's message for the same mistake (the same reader). Each region spans
// two lines so that the line is the key's own (4), not the region's (3).
TEST(RefinementSurfaceRegion, BadTransformNamesFileLineAndKey) {
    TempCase c;
    writeCube(c.dir / "constant/triSurface/zone.stl");
    struct Bad {
        const char* what;
        std::string keys;   // on line 4
        int dimension;
        std::string key;
        std::string says;
    };
    const std::string stl = "  zone: {stl: constant/triSurface/zone.stl, level: 1,\n         ";
    const std::string poly = "  zone: {polygon: [[0, 0], [1, 0], [0, 1]], level: 1,\n         ";
    const std::vector<Bad> bad = {
        {"zero scale", stl + "scale: 0}", 3, "regions.zone.scale", "> 0"},
        {"negative scale", stl + "scale: -0.5}", 3, "regions.zone.scale", "> 0"},
        {"scale not a number", stl + "scale: big}", 3, "regions.zone.scale", "expected"},
        {"rotate not a mapping", stl + "rotate: 30}", 3, "regions.zone.rotate", "mapping"},
        {"rotate without angle", stl + "rotate: {axis: [0, 0, 1]}}", 3, "regions.zone.rotate.angle", "missing"},
        {"rotate without axis in 3-D", stl + "rotate: {angle: 30}}", 3, "regions.zone.rotate.axis", "missing"},
        {"two-component axis in 3-D", stl + "rotate: {axis: [0, 1], angle: 30}}", 3, "regions.zone.rotate.axis",
         "got 2 components"},
        {"zero axis", stl + "rotate: {axis: [0, 0, 0], angle: 30}}", 3, "regions.zone.rotate.axis", "non-zero axis"},
        {"2-D axis not z", poly + "rotate: {axis: [1, 0, 0], angle: 30}}", 2, "regions.zone.rotate.axis",
         "2-D rotations turn about z"},
        {"unknown key in rotate", stl + "rotate: {axis: [0, 0, 1], angle: 30, centre: [0, 0, 0]}}", 3,
         "regions.zone.rotate.centre", "unknown key"},
        {"unknown key", stl + "scal: 0.5}", 3, "regions.zone.scal", "unknown key"},
        {"translate of the wrong dimension", stl + "translate: [1, 2]}", 3, "regions.zone.translate", "got 2 components"},
        {"scale on a box region", "  zone: {box: {min: [0, 0, 0], max: [1, 1, 1]}, level: 1,\n         scale: 2}", 3,
         "regions.zone.scale", "applies to surface regions"},
        {"translate on a distanceTo region", "  zone: {distanceTo: tank, distance: 0.1, level: 1,\n         translate: [1, 0, 0]}",
         3, "regions.zone.translate", "applies to surface regions"},
        {"rotate on a freeSurface region", "  zone: {freeSurface: true, band: 0.1, level: 1,\n         rotate: {angle: 3}}", 3,
         "regions.zone.rotate", "applies to surface regions"},
    };
    for (const auto& b : bad) {
        const auto f = c.dict(b.keys);
        expectInputError([&] { readRefinementDict(f, b.dimension); }, f, 4, b.key, b.says, b.what);
    }

    // The message (after "key '...': ") is preProcessDict's for the same transform on a wall.
    auto message = [](const std::function<void()>& read) {
        try {
            read();
        } catch (const InputError& e) {
            const std::string w = e.what(), k = "key '" + e.key() + "': ";
            return w.substr(w.find(k) + k.size());
        }
        return std::string("accepted");
    };
    for (const std::string keys : {"scale: 0", "rotate: 30", "rotate: {axis: [0, 0, 0], angle: 30}",
                                   "rotate: {axis: [0, 0, 1], angle: 30, centre: [0, 0, 0]}", "translate: [1, 2]"}) {
        const fs::path pre = c.dir / "system" / "preProcessDict";
        std::ofstream(pre) << "dp: 0.02\nwalls:\n  obstacle: {stl: constant/triSurface/zone.stl, " << keys
                           << "}\nfluid:\n  water: {box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}}\n";
        const std::string fromPre = message([&] { readPreProcessDict(pre, 3); });
        const auto f = c.dict("  zone: {stl: constant/triSurface/zone.stl, level: 1, " + keys + "}");
        const std::string fromRefine = message([&] { readRefinementDict(f, 3); });
        EXPECT_NE(fromPre, "accepted") << keys;
        EXPECT_EQ(fromRefine, fromPre) << keys;
    }
}
