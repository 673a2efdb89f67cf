// Closed-surface and body refinement regions (adaptivity/RefinementRegions.h, kinds "surface"
// and distanceTo a body): a surface region is the inside of a closed STL surface (3-D) or a
// simple polygon (2-D), grown by `distance`, read from the signed-distance grid that
// geometry/SurfaceRegionMask.h builds at start-up (adaptivity/RegionMask.h). Membership is
// checked against the analytic shape to the grid's resolution; a distanceTo-body region follows
// the body's particles when they move; through the adapt step exactly the particles inside a
// sphere split and mass is conserved.
#include "adaptivity/RefinementRegions.h"
#include "adaptivity/ResolutionAdapter.h"
#include "geometry/SurfaceRegionMask.h"
#include "geometry/Tessellation.h"
#include "io/RefinementDictionary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sph;

namespace {

struct TempCase {
    fs::path dir;
    explicit TempCase(const std::string& tag) {
        dir = fs::temp_directory_path() / ("sph-surface-region-" + std::to_string(::getpid()) + "-" + tag);
        fs::remove_all(dir);
        fs::create_directories(dir / "system");
        fs::create_directories(dir / "constant" / "triSurface");
    }
    ~TempCase() { fs::remove_all(dir); }
};

void writeAsciiStl(const fs::path& file, const geometry::TriangleSurface& s) {
    std::ofstream out(file);
    out.precision(17);
    out << "solid zone\n";
    for (const auto& t : s.triangles) {
        out << " facet normal 0 0 0\n  outer loop\n";
        for (auto i : t) out << "   vertex " << s.points[i][0] << ' ' << s.points[i][1] << ' ' << s.points[i][2] << "\n";
        out << "  endloop\n endfacet\n";
    }
    out << "endsolid zone\n";
}

RefinementRegion surfaceRegion(const std::string& key, double distance, int level) {
    RefinementRegion r;
    r.name = "zone";
    r.kind = "surface";
    r.surfaceKey = key;
    r.surfaceFile = "constant/triSurface/zone.stl";
    r.distance = distance;
    r.level = level;
    r.line = 4;
    return r;
}

// Analytic signed distance to an axis-aligned box.
double boxDistance(const Vec<3>& x, const Vec<3>& lo, const Vec<3>& hi) {
    double out2 = 0, in = -1e300;
    for (int a = 0; a < 3; ++a) {
        const double d = std::max(lo[a] - x[a], x[a] - hi[a]);
        if (d > 0) out2 += d * d;
        in = std::max(in, d);
    }
    return out2 > 0 ? std::sqrt(out2) : in;
}

constexpr double kDp = 0.02;
constexpr double kSpacing = kDp / 2;   // the solver's grid cell (Simulation.cpp)
constexpr double kMargin = 2 * 1.3 * kDp;   // one Wendland support at h = 1.3 dp

} // namespace

// A cube [0.1, 0.3]^3 from an STL file: the region (grown by 0.03 m) against the analytic box
// distance. The grid's signed distance is the exact one at the nodes; between them the
// multilinear interpolation of a 1-Lipschitz function is off by at most sqrt(3) * spacing
// (RegionMask.h), the tolerance used. The measured largest error is printed (it is about
// half a cell, at the box's edges and corners, where the distance field has kinks).
TEST(SurfaceRegion, ClosedCubeFromStlMatchesTheAnalyticBox) {
    TempCase c("cube");
    const Vec<3> lo{{0.1, 0.1, 0.1}}, hi{{0.3, 0.3, 0.3}};
    writeAsciiStl(c.dir / "constant/triSurface/zone.stl",
                  geometry::tessellateBox({0.1, 0.1, 0.1}, {0.3, 0.3, 0.3}, 0.05, false, 0, "zone"));
    RefinementSettings s;
    s.maxLevel = 2;
    const double grow = 0.03;
    s.regions = {surfaceRegion("stl", grow, 2)};
    std::vector<std::string> notes;
    geometry::buildSurfaceRegionMasks(s, c.dir / "system/refinementDict", c.dir, 3, kSpacing, kMargin, notes);
    ASSERT_TRUE(s.regions[0].mask);
    EXPECT_EQ(notes.size(), 1u);
    EXPECT_DOUBLE_EQ(s.regions[0].mask->reach, grow + kMargin);
    RefinementRegions<3> R(s.regions);

    const double tol = std::sqrt(3.0) * kSpacing;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 0.4);
    double worst = 0;
    int inside = 0, outside = 0;
    for (int n = 0; n < 20000; ++n) {
        const Vec<3> x{{u(rng), u(rng), u(rng)}};
        const double sd = boxDistance(x, lo, hi);
        worst = std::max(worst, std::abs(s.regions[0].mask->signedDistance<3>(x) - sd));
        // margin 0: the region is {sd <= grow}; with the margin {sd <= grow + margin}
        if (sd < grow - tol) {
            EXPECT_EQ(R.targetLevel(x, 0, 0), 2) << x[0] << " " << x[1] << " " << x[2];
            ++inside;
        } else if (sd > grow + tol) {
            EXPECT_EQ(R.targetLevel(x, 0, 0), 0) << x[0] << " " << x[1] << " " << x[2];
            ++outside;
        }
        if (sd < grow + kMargin - tol) {
            EXPECT_EQ(R.targetLevel(x, 0, kMargin), 2);
        }
        if (sd > grow + kMargin + tol) {
            EXPECT_EQ(R.targetLevel(x, 0, kMargin), 0);
        }
    }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(outside, 1000);
    EXPECT_LE(worst, tol);
    std::printf("cube: largest |grid - analytic| signed distance %.3g m (cell %.3g m, bound %.3g m)\n", worst,
                kSpacing, tol);
    // far from the grid: outside
    EXPECT_EQ(R.targetLevel(Vec<3>{{5, 5, 5}}, 0, kMargin), 0);
}

// A sphere (latitude-longitude triangulation, centre c, radius 0.1): every vertex is on the
// sphere and every facet inside it, so the triangulated solid lies between the radius r_in of
// its nearest facet plane and R. Points deeper than r_in - tol are in the region, points beyond
// R + tol out (tol as above). The region also moves with a prescribed motion, as a box does.
TEST(SurfaceRegion, ClosedSphereFromStlMatchesTheAnalyticSphereAndMoves) {
    TempCase c("sphere");
    const geometry::P3 centre{0.2, 0.25, 0.3};
    const double R0 = 0.1;
    const auto sphere = geometry::tessellateSphere(centre, R0, 0.02, "zone");
    double rIn = R0;
    for (const auto& t : sphere.triangles) {   // distance from the centre to each facet's plane
        Vec<3> a, b, d, x0;
        for (int k = 0; k < 3; ++k) {
            a[k] = sphere.points[t[0]][k];
            b[k] = sphere.points[t[1]][k] - a[k];
            d[k] = sphere.points[t[2]][k] - a[k];
            x0[k] = centre[k];
        }
        const Vec<3> n{{b[1] * d[2] - b[2] * d[1], b[2] * d[0] - b[0] * d[2], b[0] * d[1] - b[1] * d[0]}};
        rIn = std::min(rIn, std::abs(dot(a - x0, n)) / norm(n));
    }
    ASSERT_GT(rIn, 0.095);   // the facets are close to the sphere at this tessellation
    writeAsciiStl(c.dir / "constant/triSurface/zone.stl", sphere);
    RefinementSettings s;
    s.maxLevel = 1;
    s.regions = {surfaceRegion("stl", 0, 1)};
    s.regions[0].motion.type = RegionMotionType::linear;
    s.regions[0].motion.velocity = {0.5, 0, 0};
    std::vector<std::string> notes;
    geometry::buildSurfaceRegionMasks(s, c.dir / "system/refinementDict", c.dir, 3, kSpacing, kMargin, notes);
    RefinementRegions<3> R(s.regions);
    const double tol = std::sqrt(3.0) * kSpacing;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.15, 0.15);
    int inside = 0, outside = 0;
    for (double t : {0.0, 0.2}) {
        const Vec<3> ct{{centre[0] + 0.5 * t, centre[1], centre[2]}};
        for (int n = 0; n < 10000; ++n) {
            const Vec<3> x = ct + Vec<3>{{u(rng), u(rng), u(rng)}};
            const double r = norm(x - ct);
            if (r < rIn - tol) {
                EXPECT_EQ(R.targetLevel(x, t, 0), 1) << t << ": r = " << r;
                ++inside;
            } else if (r > R0 + tol) {
                EXPECT_EQ(R.targetLevel(x, t, 0), 0) << t << ": r = " << r;
                ++outside;
            }
        }
    }
    EXPECT_GT(inside, 1000);   // (1719 of the 20000 samples)
    EXPECT_GT(outside, 2000);
}

// 2-D: a simple polygon (an L, given clockwise: it is reoriented), against the analytic
// inside test; a point on the re-entrant corner's far side is outside.
TEST(SurfaceRegion, SimplePolygonIn2DMatchesTheAnalyticShape) {
    TempCase c("polygon");
    RefinementSettings s;
    s.maxLevel = 1;
    RefinementRegion r = surfaceRegion("polygon", 0, 1);
    // L: [0,0.4]x[0,0.1] union [0,0.1]x[0,0.4], clockwise
    r.polygon = {{0, 0, 0}, {0, 0.4, 0}, {0.1, 0.4, 0}, {0.1, 0.1, 0}, {0.4, 0.1, 0}, {0.4, 0, 0}};
    s.regions = {r};
    std::vector<std::string> notes;
    geometry::buildSurfaceRegionMasks(s, c.dir / "system/refinementDict", c.dir, 2, kSpacing, kMargin, notes);
    RefinementRegions<2> R(s.regions);
    // distance to the L (exact: min over the two rectangles of the distance to each, inside
    // where either contains the point)
    auto inL = [](double x, double y) {
        return (x > 0 && x < 0.4 && y > 0 && y < 0.1) || (x > 0 && x < 0.1 && y > 0 && y < 0.4);
    };
    const double tol = std::sqrt(2.0) * kSpacing;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.1, 0.5);
    int in = 0, out = 0;
    for (int n = 0; n < 20000; ++n) {
        const double x = u(rng), y = u(rng);
        // the point is decided if the whole disc of radius tol around it is on one side
        bool allIn = true, allOut = true;
        for (int k = 0; k < 16; ++k) {
            const double a = 2 * M_PI * k / 16;
            for (double rr : {0.0, 0.5 * tol, tol}) {
                const bool i = inL(x + rr * std::cos(a), y + rr * std::sin(a));
                allIn = allIn && i;
                allOut = allOut && !i;
            }
        }
        if (allIn) {
            EXPECT_EQ(R.targetLevel(Vec<2>{{x, y}}, 0, 0), 1) << x << " " << y;
            ++in;
        } else if (allOut) {
            EXPECT_EQ(R.targetLevel(Vec<2>{{x, y}}, 0, 0), 0) << x << " " << y;
            ++out;
        }
    }
    EXPECT_GT(in, 1000);
    EXPECT_GT(out, 5000);
    EXPECT_EQ(R.targetLevel(Vec<2>{{0.3, 0.3}}, 0, 0), 0);   // the L's notch
}

// The grid must answer out to the hysteresis margin: an adapter with a larger margin than the
// grid was built for refuses it (it would call points inside the margin "outside").
TEST(SurfaceRegion, AdapterRefusesAGridShorterThanItsMargin) {
    TempCase c("short");
    writeAsciiStl(c.dir / "constant/triSurface/zone.stl",
                  geometry::tessellateBox({0.1, 0.1, 0.1}, {0.2, 0.2, 0.2}, 0.05, false, 0, "zone"));
    RefinementSettings s;
    s.maxLevel = 1;
    s.stencil = "icosahedron";
    s.regions = {surfaceRegion("stl", 0, 1)};
    std::vector<std::string> notes;
    geometry::buildSurfaceRegionMasks(s, c.dir / "system/refinementDict", c.dir, 3, kSpacing, 0.5 * kMargin, notes);
    EXPECT_THROW(ResolutionAdapter<3>(s, KernelType::wendlandC2, 1.3 * kDp, kMargin, 1000 * kDp * kDp * kDp),
                 std::invalid_argument);
    RefinementRegion bare = surfaceRegion("stl", 0, 1);   // no grid at all: a wiring error
    EXPECT_THROW(RefinementRegions<3>({bare}), std::invalid_argument);
}

// Through the adapt step: a 3-D lattice of fluid particles (dp 0.02) and a sphere region of
// radius 0.1 m; after one pass every particle deeper than r_in - tol has split and none beyond
// R + tol, mass is conserved to round-off; further passes split nothing more (level 1 is the
// region's level) and merge nothing (the daughters lie within the margin of the region).
TEST(SurfaceRegion, AdaptSplitsExactlyTheParticlesInsideTheSphere) {
    TempCase c("adapt");
    const geometry::P3 centre{0.2, 0.2, 0.2};
    const double R0 = 0.1;
    const auto sphere = geometry::tessellateSphere(centre, R0, 0.02, "zone");
    writeAsciiStl(c.dir / "constant/triSurface/zone.stl", sphere);
    RefinementSettings s;
    s.maxLevel = 1;
    s.stencil = "icosahedron";
    s.regions = {surfaceRegion("stl", 0, 1)};
    std::vector<std::string> notes;
    geometry::buildSurfaceRegionMasks(s, c.dir / "system/refinementDict", c.dir, 3, kSpacing, kMargin, notes);
    const double h = 1.3 * kDp, m = 1000 * kDp * kDp * kDp;
    ParticleSet<3> P;
    std::int64_t id = 0;
    for (int k = 0; k < 20; ++k)
        for (int j = 0; j < 20; ++j)
            for (int i = 0; i < 20; ++i)
                P.push_back(Vec<3>{{(i + 0.5) * kDp, (j + 0.5) * kDp, (k + 0.5) * kDp}}, Vec<3>::zero(), 1000, m, h,
                            ParticleType::fluid, id++);
    const Vec<3> ct{{centre[0], centre[1], centre[2]}};
    std::size_t expectIn = 0, uncertain = 0;
    const double tol = std::sqrt(3.0) * kSpacing, rIn = 0.095;   // rIn: as measured in the sphere test (> 0.095)
    for (std::size_t i = 0; i < P.size(); ++i) {
        const double r = norm(P.x[i] - ct);
        if (r < rIn - tol) ++expectIn;
        else if (r <= R0 + tol) ++uncertain;
    }
    ResolutionAdapter<3> A(s, KernelType::wendlandC2, h, 2 * h, m);
    double mass0 = 0;
    for (double mi : P.mass) mass0 += mi;
    const AdaptCounts a = A.adapt(P, 0, {});
    EXPECT_GE(a.splits, expectIn);
    EXPECT_LE(a.splits, expectIn + uncertain);
    // every daughter (level 1) comes from a mother within R + tol of the centre; the stencil
    // puts daughters at most eps h from the mother
    for (std::size_t i = 0; i < P.size(); ++i) {
        const double r = norm(P.x[i] - ct);
        if (P.level[i] == 0) EXPECT_GE(r, rIn - tol);
        else EXPECT_LE(r, R0 + tol + A.plan().eps * h + 1e-12);
    }
    double mass1 = 0;
    for (double mi : P.mass) mass1 += mi;
    EXPECT_NEAR(mass1, mass0, 1e-12 * mass0);   // splitting conserves mass exactly (round-off)
    for (int pass = 0; pass < 3; ++pass) {
        const AdaptCounts b = A.adapt(P, 0, {});
        EXPECT_EQ(b.splits, 0u);
        EXPECT_EQ(b.merges, 0u);
    }
    std::printf("sphere adapt: %zu splits (%zu certain inside, %zu within the grid tolerance of the surface)\n",
                a.splits, expectIn, uncertain);
}

// distanceTo a body, bound through resolveRefinementTargets to the body's id range (state
// string bodyPatches) with the surface gap dp/2: the region is every point within distance +
// dp/2 of the body particles' centres, and it follows the particles when they move.
TEST(SurfaceRegion, DistanceToABodyFollowsTheBodysParticles) {
    const double dp = 0.01, h = 1.3 * dp, m = 1000 * dp * dp;
    ParticleSet<2> P;
    // a 10 x 10 body block centred at (0.5, 0.5): ids 500..599 (after 500 "fluid" ids)
    auto place = [&](Vec<2> c) {
        for (int j = 0; j < 10; ++j)
            for (int i = 0; i < 10; ++i) {
                const std::size_t k = std::size_t(j * 10 + i);
                const Vec<2> x{{c[0] + (i - 4.5) * dp, c[1] + (j - 4.5) * dp}};
                if (P.size() < 100) P.push_back(x, Vec<2>::zero(), 1000, m, h, ParticleType::body, 500 + std::int64_t(k));
                else P.x[k] = x;
            }
    };
    place(Vec<2>{{0.5, 0.5}});
    RefinementSettings s;
    s.maxLevel = 1;
    RefinementRegion r;
    r.name = "wake";
    r.kind = "distanceTo";
    r.target = "cylinder";
    r.distance = 0.05;
    r.level = 1;
    r.line = 5;
    s.regions = {r};
    resolveRefinementTargets(s, "refinementDict", "tank 0 400 0 0 0 1 1 0 ", {"cylinder"}, "cylinder 500 100 ",
                             0.5 * dp);
    ASSERT_EQ(s.regions[0].targetFirst, 500);
    ASSERT_EQ(s.regions[0].targetCount, 100);
    ASSERT_EQ(s.regions[0].surfaceGap, 0.5 * dp);
    RefinementRegions<2> R(s.regions);
    // The block's right face (outer particle centres at x = c + 0.045) is at x = c + 0.05: along
    // a particle row (y = c + dp/2) the region ends at the face + 0.05.
    for (Vec<2> c : {Vec<2>{{0.5, 0.5}}, Vec<2>{{0.8, 0.3}}}) {
        place(c);
        R.updateSurfaces(P, 0);
        const double face = c[0] + 0.05, row = c[1] + 0.5 * dp;
        EXPECT_EQ(R.targetLevel(Vec<2>{{face + 0.05 - 1e-9, row}}, 0, 0), 1);
        EXPECT_EQ(R.targetLevel(Vec<2>{{face + 0.05 + 1e-6, row}}, 0, 0), 0);
        EXPECT_EQ(R.targetLevel(c, 0, 0), 1);
    }
    // where the body was, nothing is left
    EXPECT_EQ(R.targetLevel(Vec<2>{{0.5, 0.5}}, 0, 0), 0);
}

namespace {

Vec<3> crossProduct(const Vec<3>& a, const Vec<3>& b) {
    return Vec<3>{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

// v turned by `degrees` about `axis` through the origin (right hand), with the unit quaternion
// q = (w, u) = (cos(a/2), sin(a/2) k): q v q^-1 = v + 2 w (u x v) + 2 u x (u x v). Written
// independently of the Rodrigues form geometry/SurfaceFile.cpp uses, so a wrong sign or
// axis there shows.
Vec<3> quaternionRotate(const Vec<3>& axis, double degrees, const Vec<3>& v) {
    const double a = degrees * M_PI / 180;
    const Vec<3> u = (std::sin(a / 2) / norm(axis)) * axis;
    const Vec<3> uv = crossProduct(u, v);
    return v + (2 * std::cos(a / 2)) * uv + 2.0 * crossProduct(u, uv);
}

} // namespace

// refinementDict `scale`, `rotate`, `translate` on a closed surface (io/RefinementDictionary.h,
// the preProcessDict shapes' reader io/ShapeTransformKeys.h): the unit cube [0, 1]^3 of the
// STL, scaled by 0.5, turned 40 degrees about [1, 2, 3], moved by [0.3, 0.2, 0.1], and then
// moved by a linear motion. The region must be the analytically transformed cube: x is inside
// iff p = R^T (x - T - v t) / 0.5 lies in [0, 1]^3, and as scale, rotation and translation form
// a similarity of ratio 0.5, the exact signed distance is 0.5 boxDistance(p). The cube's faces
// are planar, so the triangulated solid is the cube itself, and the grid's only error is the
// interpolation bound sqrt(3) * spacing (RegionMask.h; float storage adds ~1e-7 m): points
// farther than that from the surface must be classified right. Points just inside and just
// outside are placed at tol + spacing/4 from a face along its normal (away from the face's
// edges, so the exact distance is that offset); a wrong order (say translation before scale)
// or a wrong rotation moves the faces by far more than tol (they shift by ~0.1 m).
TEST(SurfaceRegion, TransformedUnitCubeMatchesTheAnalyticallyTransformedCube) {
    TempCase c("transform");
    writeAsciiStl(c.dir / "constant/triSurface/zone.stl",
                  geometry::tessellateBox({0, 0, 0}, {1, 1, 1}, 0.25, false, 0, "zone"));
    const fs::path dict = c.dir / "system/refinementDict";
    std::ofstream(dict) << "maxLevel: 1\n"
                           "regions:\n"
                           "  zone: {stl: constant/triSurface/zone.stl, level: 1, scale: 0.5,\n"
                           "         rotate: {axis: [1, 2, 3], angle: 40}, translate: [0.3, 0.2, 0.1],\n"
                           "         motion: {type: linear, velocity: [0.5, 0, 0]}}\n";
    auto s = readRefinementDict(dict, 3);
    ASSERT_TRUE(s);
    std::vector<std::string> notes;
    geometry::buildSurfaceRegionMasks(*s, dict, c.dir, 3, kSpacing, kMargin, notes);
    ASSERT_TRUE(s->regions[0].mask);
    RefinementRegions<3> R(s->regions);

    const double scale = 0.5, angle = 40;
    const Vec<3> axis{{1, 2, 3}}, T{{0.3, 0.2, 0.1}}, v{{0.5, 0, 0}};
    const Vec<3> zero = Vec<3>::zero(), one{{1, 1, 1}};
    auto place = [&](const Vec<3>& p, double t) { return quaternionRotate(axis, angle, scale * p) + T + t * v; };
    auto exactDistance = [&](const Vec<3>& x, double t) {
        const Vec<3> p = (1 / scale) * quaternionRotate(axis, -angle, x - T - t * v);
        return scale * boxDistance(p, zero, one);
    };
    const double tol = std::sqrt(3.0) * kSpacing;
    const double off = tol + 0.25 * kSpacing;   // world offset from a face
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> face(off / scale, 1 - off / scale), u(-0.2, 1.2);
    int inside = 0, outside = 0;
    for (double t : {0.0, 0.2}) {
        for (int n = 0; n < 3000; ++n) {
            // a point on face n % 6 of the file's cube, away from its edges by off / scale
            const int a = (n % 6) / 2, side = n % 2;
            Vec<3> p{{face(rng), face(rng), face(rng)}}, normal = zero;
            p[a] = side;
            normal[a] = side ? 1 : -1;
            const Vec<3> in = place(p - (off / scale) * normal, t), out = place(p + (off / scale) * normal, t);
            ASSERT_NEAR(exactDistance(in, t), -off, 1e-12);
            ASSERT_NEAR(exactDistance(out, t), off, 1e-12);
            EXPECT_EQ(R.targetLevel(in, t, 0), 1) << "t " << t << ": " << in[0] << " " << in[1] << " " << in[2];
            EXPECT_EQ(R.targetLevel(out, t, 0), 0) << "t " << t << ": " << out[0] << " " << out[1] << " " << out[2];
        }
        // anywhere around the cube (its placed bounding box is within [-0.2, 1.2]^3 of the
        // file's frame mapped forward): the grid against the exact distance
        for (int n = 0; n < 10000; ++n) {
            const Vec<3> x = place(Vec<3>{{u(rng), u(rng), u(rng)}}, t);
            const double sd = exactDistance(x, t);
            // (the grid answers out to reach = kMargin from the surface, +infinity beyond)
            if (t == 0 && sd <= kMargin) {
                EXPECT_LE(std::abs(s->regions[0].mask->signedDistance<3>(x) - sd), tol);
            }
            if (sd < -tol) {
                EXPECT_EQ(R.targetLevel(x, t, 0), 1);
                ++inside;
            } else if (sd > tol) {
                EXPECT_EQ(R.targetLevel(x, t, 0), 0);
                ++outside;
            }
            if (sd < kMargin - tol) {
                EXPECT_EQ(R.targetLevel(x, t, kMargin), 1);
            }
            if (sd > kMargin + tol) {
                EXPECT_EQ(R.targetLevel(x, t, kMargin), 0);
            }
        }
    }
    EXPECT_GT(inside, 5000);   // about half of the samples: the sampled box is 1.4^3 of the cube's 1
    EXPECT_GT(outside, 5000);
    // the cube's centre, placed
    EXPECT_EQ(R.targetLevel(place(Vec<3>{{0.5, 0.5, 0.5}}, 0), 0, 0), 1);
}

// 2-D: a polygon region (the unit square) scaled by 0.5, turned 30 degrees about z (axis left
// out, as preProcessDict allows in 2-D) and moved by [0.4, 0.1]: points tol + spacing/4 inside
// and outside its edges (tol = sqrt(2) spacing, the 2-D interpolation bound) are classified
// as the analytically placed square says.
TEST(SurfaceRegion, TransformedPolygonIn2DMatchesTheAnalyticallyPlacedSquare) {
    TempCase c("transform2d");
    const fs::path dict = c.dir / "system/refinementDict";
    std::ofstream(dict) << "maxLevel: 1\n"
                           "regions:\n"
                           "  patch: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]], level: 1, scale: 0.5,\n"
                           "          rotate: {angle: 30}, translate: [0.4, 0.1]}\n";
    auto s = readRefinementDict(dict, 2);
    ASSERT_TRUE(s);
    std::vector<std::string> notes;
    geometry::buildSurfaceRegionMasks(*s, dict, c.dir, 2, kSpacing, kMargin, notes);
    RefinementRegions<2> R(s->regions);
    const double a = 30 * M_PI / 180, scale = 0.5;
    auto place = [&](double px, double py) {
        return Vec<2>{{scale * (std::cos(a) * px - std::sin(a) * py) + 0.4, scale * (std::sin(a) * px + std::cos(a) * py) + 0.1}};
    };
    const double tol = std::sqrt(2.0) * kSpacing, off = (tol + 0.25 * kSpacing) / scale;
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> edge(off, 1 - off);
    for (int n = 0; n < 2000; ++n) {
        const int k = n % 4;   // bottom, right, top, left edge of the file's square
        const double q = edge(rng);
        const double px[4] = {q, 1, q, 0}, py[4] = {0, q, 1, q}, nx[4] = {0, 1, 0, -1}, ny[4] = {-1, 0, 1, 0};
        EXPECT_EQ(R.targetLevel(place(px[k] - off * nx[k], py[k] - off * ny[k]), 0, 0), 1) << n;
        EXPECT_EQ(R.targetLevel(place(px[k] + off * nx[k], py[k] + off * ny[k]), 0, 0), 0) << n;
    }
}
