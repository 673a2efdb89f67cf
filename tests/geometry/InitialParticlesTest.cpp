// Unit tests of lib/geometry: the lattice, box walls, fluid filling, the hydrostatic start.
// Counts are checked against hand formulas: a lattice-aligned box of size L holds L/dp points
// per axis, and a closed box wall nLayers thick around an inner box of N points per axis
// holds prod(N + 2 nLayers) - prod(N) particles.

#include "geometry/InitialParticles.h"
#include "geometry/Lattice.h"
#include "geometry/Region.h"
#include "kernels/KernelSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <unordered_set>

using namespace sph;
using namespace sph::geometry;

namespace {

WallSpec boxWall(const std::string& name, Vector3 min, Vector3 max, unsigned open = 0) {
    WallSpec w;
    w.name = name;
    w.kind = "box";
    w.box.min = min;
    w.box.max = max;
    w.openFaces = open;
    return w;
}

FluidSpec boxFluid(const std::string& name, Vector3 min, Vector3 max) {
    FluidSpec f;
    f.name = name;
    f.kind = "box";
    f.box.min = min;
    f.box.max = max;
    return f;
}

FluidSpec fillBelow(const std::string& name, double level) {
    FluidSpec f;
    f.name = name;
    f.kind = "fillBelow";
    f.level = level;
    return f;
}

PhysicalProperties water(int dim) {
    PhysicalProperties p;
    p.dimension = dim;
    p.rho0 = 1000;
    p.gravity = dim == 2 ? Vector3{0, -9.81, 0} : Vector3{0, 0, -9.81};
    return p;
}

template <int D>
std::set<std::array<long long, D>> cellsOf(const InitialParticles<D>& r, ParticleType t) {
    std::set<std::array<long long, D>> s;
    for (std::size_t i = 0; i < r.particles.size(); ++i) {
        if (r.particles.type[i] != std::uint8_t(t)) continue;
        std::array<long long, D> c;
        for (int k = 0; k < D; ++k)
            c[k] = std::llround((r.particles.x[i][k] - r.latticeOrigin[k]) / r.dp - 0.5);
        s.insert(c);
    }
    return s;
}

template <int D>
void expectNoCoincidentParticles(const InitialParticles<D>& r) {
    std::set<std::array<long long, D>> all;
    for (std::size_t i = 0; i < r.particles.size(); ++i) {
        std::array<long long, D> c;
        for (int k = 0; k < D; ++k) {
            const double t = (r.particles.x[i][k] - r.latticeOrigin[k]) / r.dp - 0.5;
            c[k] = std::llround(t);
            EXPECT_NEAR(t, double(c[k]), 1e-9) << "particle " << i << " is off the lattice";
        }
        EXPECT_TRUE(all.insert(c).second) << "particle " << i << " coincides with another";
    }
}

} // namespace

TEST(Lattice, insideRangesAndPoints) {
    Lattice<2> lat{{{0.0, 0.0}}, 0.02};
    IndexRange r = lat.inside(0, 0.0, 1.0);
    EXPECT_EQ(r.lo, 0);
    EXPECT_EQ(r.hi, 49);
    EXPECT_EQ(r.size(), 50);
    EXPECT_NEAR(lat.point({{0, 0}})[0], 0.01, 1e-15);
    // A face on a lattice point excludes that point.
    IndexRange s = lat.inside(1, 0.0, 0.51);   // 0.51 = point 25
    EXPECT_EQ(s.hi, 24);
    IndexRange t = lat.inside(0, -0.1, 0.0);   // outside the origin: -5..-1
    EXPECT_EQ(t.lo, -5);
    EXPECT_EQ(t.hi, -1);
    int count = 0;
    forEachIndex<3>({{-1, 0, 2}}, {{1, 1, 2}}, [&](const Index<3>&) { ++count; });
    EXPECT_EQ(count, 3 * 2 * 1);
}

TEST(Lattice, keysAreUniqueForNegativeIndices) {
    std::unordered_set<std::uint64_t> keys;
    forEachIndex<3>({{-3, -3, -3}}, {{3, 3, 3}},
                    [&](const Index<3>& i) { EXPECT_TRUE(keys.insert(latticeKey<3>(i)).second); });
    EXPECT_EQ(keys.size(), 7u * 7u * 7u);
}

TEST(Regions, boxAndLevelAndIntersection) {
    BoxRegion<2> box({{0, 0}}, {{1, 1}}, 1e-9);
    BelowLevelRegion<2> below(1, 0.5, 1e-9);
    EXPECT_TRUE(box.contains({{0.5, 0.5}}));
    EXPECT_FALSE(box.contains({{1.0, 0.5}}));   // on a face: outside
    EXPECT_TRUE(below.contains({{7.0, 0.49}}));
    EXPECT_FALSE(below.contains({{0.0, 0.5}}));
    IntersectionRegion<2> both({&box, &below});
    EXPECT_TRUE(both.contains({{0.5, 0.25}}));
    EXPECT_FALSE(both.contains({{0.5, 0.75}}));
    EXPECT_FALSE(both.contains({{1.5, 0.25}}));
    EXPECT_TRUE(both.bounds().bounded());
    EXPECT_DOUBLE_EQ(both.bounds().max[1], 0.5);
}

TEST(WallLayers, atLeastOneSupport) {
    Schemes s;
    s.hOverDp = 1.3;
    EXPECT_EQ(wallLayers(s), 3);      // ceil(2.6)
    s.hOverDp = 1.5;
    EXPECT_EQ(wallLayers(s), 3);      // exactly 3
    s.hOverDp = 1.414;
    EXPECT_EQ(wallLayers(s), 3);
    s.hOverDp = 1.0;
    EXPECT_EQ(wallLayers(s), 2);
    s.kernel = KernelType::quinticSpline;
    EXPECT_EQ(wallLayers(s), 3);
}

TEST(BoxWalls2D, closedBoxCounts) {
    PreProcessSettings pre;
    pre.dp = 0.1;
    pre.walls = {boxWall("tank", {0, 0, 0}, {1, 1, 0})};
    pre.fluids = {boxFluid("column", {0, 0, 0}, {0.5, 0.5, 0})};
    Schemes s;   // wendlandC2, hOverDp 1.3 -> 3 layers
    auto r = buildInitialParticles<2>(pre, water(2), s);
    ASSERT_EQ(r.nLayers, 3);
    const int N = 10, L = 3;
    EXPECT_EQ(r.nWall, std::size_t((N + 2 * L) * (N + 2 * L) - N * N));   // 156
    EXPECT_EQ(r.nFluid, 25u);                                            // 0.25 / 0.01
    EXPECT_EQ(r.particles.size(), r.nWall + r.nFluid);
    ASSERT_EQ(r.entries.size(), 2u);
    EXPECT_EQ(r.entries[0].count, r.nWall);
    EXPECT_EQ(r.entries[1].count, r.nFluid);
    EXPECT_TRUE(r.warnings.empty());
    expectNoCoincidentParticles(r);
    // Fluid particles sit dp/2 from the wall faces; wall particles (k + 1/2) dp outside.
    double minFluidX = 1e9, minWallX = 1e9;
    for (std::size_t i = 0; i < r.particles.size(); ++i) {
        if (r.particles.type[i] == 0) minFluidX = std::min(minFluidX, r.particles.x[i][0]);
        else minWallX = std::min(minWallX, r.particles.x[i][0]);
    }
    EXPECT_NEAR(minFluidX, 0.05, 1e-12);
    EXPECT_NEAR(minWallX, -0.25, 1e-12);
}

TEST(BoxWalls2D, openTopRemovesTopSlab) {
    PreProcessSettings pre;
    pre.dp = 0.1;
    pre.walls = {boxWall("tank", {0, 0, 0}, {1, 1, 0}, faceYMax)};
    pre.fluids = {fillBelow("water", 0.5)};
    auto r = buildInitialParticles<2>(pre, water(2), Schemes{});
    const int N = 10, L = 3;
    EXPECT_EQ(r.nWall, std::size_t((N + 2 * L) * (N + L) - N * N));   // 108
    EXPECT_EQ(r.nFluid, 50u);
    double maxWallY = -1e9;
    for (std::size_t i = 0; i < r.nWall; ++i) maxWallY = std::max(maxWallY, r.particles.x[i][1]);
    EXPECT_NEAR(maxWallY, 0.95, 1e-12);   // side walls stop at the inner box's top
    expectNoCoincidentParticles(r);
}

TEST(BoxWalls3D, closedAndOpenCounts) {
    PreProcessSettings pre;
    pre.dp = 0.1;
    pre.walls = {boxWall("tank", {0, 0, 0}, {0.4, 0.3, 0.5})};
    pre.fluids = {boxFluid("column", {0, 0, 0}, {0.2, 0.3, 0.2})};
    auto r = buildInitialParticles<3>(pre, water(3), Schemes{});
    EXPECT_EQ(r.nWall, std::size_t(10 * 9 * 11 - 4 * 3 * 5));   // 930
    EXPECT_EQ(r.nFluid, 12u);                                  // 0.012 / 0.001
    expectNoCoincidentParticles(r);

    pre.walls[0].openFaces = faceZMax;
    auto o = buildInitialParticles<3>(pre, water(3), Schemes{});
    EXPECT_EQ(o.nWall, std::size_t(10 * 9 * 8 - 4 * 3 * 5));   // 660
    EXPECT_EQ(o.nFluid, 12u);

    pre.walls[0].openFaces = faceZMax | faceXMin;   // two open faces
    auto t = buildInitialParticles<3>(pre, water(3), Schemes{});
    EXPECT_EQ(t.nWall, std::size_t(7 * 9 * 8 - 4 * 3 * 5));
    expectNoCoincidentParticles(t);
}

TEST(Fluid, wallsWinAndNoDoubleFill) {
    PreProcessSettings pre;
    pre.dp = 0.1;
    pre.walls = {boxWall("tank", {0, 0, 0}, {1, 1, 0})};
    pre.fluids = {boxFluid("a", {0, 0, 0}, {0.5, 0.5, 0}), boxFluid("b", {0.3, 0, 0}, {0.8, 0.5, 0}),
                  boxFluid("big", {-0.5, -0.5, 0}, {1.5, 1.5, 0})};
    auto r = buildInitialParticles<2>(pre, water(2), Schemes{});
    ASSERT_EQ(r.entries.size(), 4u);
    EXPECT_EQ(r.entries[1].count, 25u);
    EXPECT_EQ(r.entries[2].count, 15u);            // 5 x 5 box, 2 x 5 already filled
    EXPECT_EQ(r.entries[2].alreadyFilled, 10u);
    EXPECT_EQ(r.entries[3].count, 100u - 40u);     // the rest of the inner box, never the walls
    EXPECT_EQ(r.nFluid, 100u);
    EXPECT_EQ(r.nWall, 156u);
    ASSERT_EQ(r.warnings.size(), 1u);              // "big" reaches into the walls
    EXPECT_NE(r.warnings[0].find("'big'"), std::string::npos);
    expectNoCoincidentParticles(r);
    auto fluid = cellsOf(r, ParticleType::fluid);
    auto wall = cellsOf(r, ParticleType::wall);
    for (const auto& c : fluid) EXPECT_EQ(wall.count(c), 0u);
}

TEST(Fluid, overlappingWallsDoNotDuplicate) {
    PreProcessSettings pre;
    pre.dp = 0.1;
    pre.walls = {boxWall("a", {0, 0, 0}, {1, 1, 0}), boxWall("b", {0, 0, 0}, {1, 1, 0})};
    pre.fluids = {fillBelow("water", 0.3)};
    auto r = buildInitialParticles<2>(pre, water(2), Schemes{});
    EXPECT_EQ(r.entries[0].count, 156u);
    EXPECT_EQ(r.entries[1].count, 0u);
    EXPECT_EQ(r.nFluid, 30u);
    expectNoCoincidentParticles(r);
}

TEST(Fluid, emptyEntryWarns) {
    PreProcessSettings pre;
    pre.dp = 0.1;
    pre.walls = {boxWall("tank", {0, 0, 0}, {1, 1, 0})};
    pre.fluids = {fillBelow("water", 0.3), boxFluid("outside", {2, 2, 0}, {3, 3, 0})};
    auto r = buildInitialParticles<2>(pre, water(2), Schemes{});
    EXPECT_EQ(r.entries[2].count, 0u);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("outside"), std::string::npos);
}

TEST(Fluid, unalignedWallWarns) {
    PreProcessSettings pre;
    pre.dp = 0.1;
    pre.walls = {boxWall("tank", {0, 0, 0}, {1.03, 1, 0})};
    pre.fluids = {fillBelow("water", 0.3)};
    auto r = buildInitialParticles<2>(pre, water(2), Schemes{});
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("tank"), std::string::npos);
    EXPECT_EQ(r.nFluid, 30u);   // points at 0.05 .. 0.95 in x: 10 columns
    EXPECT_NE(r.warnings[0].find("max x 1.03 -> 1"), std::string::npos) << r.warnings[0];
}

// An off-lattice face moves to the lattice plane its particles represent (half-way between
// the last fluid column at 0.95 and the first wall column at 1.05), so the wall normals, the
// LUST stencil and the boundary elements describe the tank the particles form: every wall
// particle's distance is then (k + 1/2) dp, as with an aligned tank. Before the move, the
// column at 1.05 had distance 0.02 from the given face 1.03, and LUST blew up at such a face.
TEST(Fluid, unalignedBoxFacesMoveToTheLattice) {
    PreProcessSettings pre;
    pre.dp = 0.1;
    pre.walls = {boxWall("tank", {0, 0, 0}, {1.03, 1, 0})};
    pre.fluids = {fillBelow("water", 0.3)};
    auto r = buildInitialParticles<2>(pre, water(2), Schemes{});
    ASSERT_EQ(r.wallBoxes.size(), 1u);
    EXPECT_NEAR(r.wallBoxes[0].max[0], 1.0, 1e-12);
    EXPECT_NEAR(r.wallBoxes[0].min[0], 0.0, 1e-12);
    EXPECT_NEAR(r.wallBoxes[0].max[1], 1.0, 1e-12);
    for (std::size_t i = 0; i < r.nWall; ++i) {
        const double layers = r.boundary.distance[i] / pre.dp - 0.5;
        EXPECT_NEAR(layers, std::round(layers), 1e-9) << "wall particle " << i;
        EXPECT_GE(r.boundary.distance[i], 0.5 * pre.dp - 1e-12) << "wall particle " << i;
    }
}

// Every lattice point within one kernel support of a fluid particle that lies outside the
// tank's inner box must be a wall particle: the wall is thick enough everywhere, corners too.
template <int D>
void expectFullWallStencil(const InitialParticles<D>& r, const Vector3& innerMin,
                           const Vector3& innerMax, unsigned open) {
    auto wall = cellsOf(r, ParticleType::wall);
    const long long reach = (long long)std::ceil(r.supportRadius / r.dp) + 1;
    std::size_t checked = 0;
    for (std::size_t i = r.nWall; i < r.particles.size(); ++i) {
        std::array<long long, D> c;
        for (int k = 0; k < D; ++k)
            c[k] = std::llround((r.particles.x[i][k] - r.latticeOrigin[k]) / r.dp - 0.5);
        Index<D> lo, hi;
        for (int k = 0; k < D; ++k) {
            lo[k] = c[k] - reach;
            hi[k] = c[k] + reach;
        }
        forEachIndex<D>(lo, hi, [&](const Index<D>& q) {
            Vec<D> xq;
            double d2 = 0;
            bool outside = false, beyondOpen = false;
            for (int k = 0; k < D; ++k) {
                xq[k] = r.latticeOrigin[k] + (double(q[k]) + 0.5) * r.dp;
                d2 += (xq[k] - r.particles.x[i][k]) * (xq[k] - r.particles.x[i][k]);
                if (xq[k] < innerMin[k]) {
                    outside = true;
                    beyondOpen = beyondOpen || (open & (1u << (2 * k)));
                }
                if (xq[k] > innerMax[k]) {
                    outside = true;
                    beyondOpen = beyondOpen || (open & (1u << (2 * k + 1)));
                }
            }
            if (d2 >= r.supportRadius * r.supportRadius || !outside || beyondOpen) return;
            std::array<long long, D> qc;
            for (int k = 0; k < D; ++k) qc[k] = q[k];
            ++checked;
            EXPECT_EQ(wall.count(qc), 1u) << "missing wall particle near fluid particle " << i;
        });
    }
    EXPECT_GT(checked, 0u);
}

TEST(BoxWalls2D, fullWallStencilUnderEveryFluidParticle) {
    for (double hOverDp : {1.0, 1.3, 1.414, 2.0}) {
        PreProcessSettings pre;
        pre.dp = 0.05;
        pre.walls = {boxWall("tank", {0, 0, 0}, {1, 0.6, 0}, faceYMax)};
        pre.fluids = {fillBelow("water", 0.6)};
        Schemes s;
        s.hOverDp = hOverDp;
        auto r = buildInitialParticles<2>(pre, water(2), s);
        EXPECT_EQ(r.nFluid, 20u * 12u);
        expectFullWallStencil<2>(r, pre.walls[0].box.min, pre.walls[0].box.max, faceYMax);
    }
}

TEST(BoxWalls3D, fullWallStencilUnderEveryFluidParticle) {
    PreProcessSettings pre;
    pre.dp = 0.05;
    pre.walls = {boxWall("tank", {0, 0, 0}, {0.4, 0.3, 0.3})};
    pre.fluids = {fillBelow("water", 0.3)};
    Schemes s;
    s.kernel = KernelType::cubicSpline;
    s.hOverDp = 1.2;
    auto r = buildInitialParticles<3>(pre, water(3), s);
    EXPECT_EQ(r.nLayers, 3);
    EXPECT_EQ(r.nFluid, 8u * 6u * 6u);
    expectFullWallStencil<3>(r, pre.walls[0].box.min, pre.walls[0].box.max, 0);
}

TEST(Hydrostatic, densityProfileAndAutoC0) {
    PreProcessSettings pre;
    pre.dp = 0.05;
    pre.walls = {boxWall("tank", {0, 0, 0}, {2, 2, 0})};
    pre.fluids = {fillBelow("water", 1.5)};
    PhysicalProperties ph = water(2);
    ph.equationOfState.coefSound = 10;
    auto r = buildInitialParticles<2>(pre, ph, Schemes{});
    const double g = 9.81, rho0 = 1000, gamma = 7;
    EXPECT_EQ(r.nFluid, 40u * 30u);
    EXPECT_NEAR(r.Hfluid, 1.5, 1e-12);
    EXPECT_NEAR(r.c0, 10 * std::sqrt(g * 1.5), 1e-12);
    EXPECT_NEAR(r.B, r.c0 * r.c0 * rho0 / gamma, 1e-6);
    const auto& P = r.particles;
    std::size_t sideWet = 0, dry = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        const double x = P.x[i][0], y = P.x[i][1];
        double depth;
        if (P.type[i] == 0) {
            depth = 1.5 - y;
        } else if (y > 1.5) {
            depth = 0;   // dry side wall and lid
            ++dry;
        } else {
            depth = 1.5 - y;   // bottom under a column or side wall beside the water
            if (x < 0 || x > 2) ++sideWet;
        }
        const double rho = rho0 * std::pow(1 + rho0 * g * depth / r.B, 1 / gamma);
        EXPECT_NEAR(P.rho[i], rho, 1e-9 * rho) << "particle " << i << " at " << x << " " << y;
        EXPECT_NEAR(r.p[i], rho0 * g * depth, 1e-6 * (1 + rho0 * g * depth));
        EXPECT_DOUBLE_EQ(P.mass[i], P.rho[i] * 0.05 * 0.05);  // m / rho = lattice volume
        EXPECT_DOUBLE_EQ(P.h[i], 1.3 * 0.05);
        EXPECT_EQ(P.id[i], std::int64_t(i));
        EXPECT_EQ(P.level[i], 0);
        EXPECT_EQ(P.v[i][0], 0.0);
        EXPECT_EQ(P.v[i][1], 0.0);
        EXPECT_EQ(P.type[i], i < r.nWall ? 1 : 0);   // walls first
    }
    EXPECT_EQ(sideWet, 2u * 3u * 30u + 2u * 3u * 3u);   // side walls beside the water + bottom corners
    EXPECT_GT(dry, 0u);
}

TEST(Hydrostatic, damBreakColumnAndDryBed) {
    PreProcessSettings pre;
    pre.dp = 0.02;
    pre.walls = {boxWall("tank", {0, 0, 0}, {4, 4, 0})};
    pre.fluids = {boxFluid("column", {0, 0, 0}, {1, 2, 0})};
    PhysicalProperties ph = water(2);
    ph.equationOfState.coefSound = 20;
    auto r = buildInitialParticles<2>(pre, ph, Schemes{});
    EXPECT_EQ(r.nFluid, 5000u);
    EXPECT_EQ(r.nWall, std::size_t(206 * 206 - 200 * 200));   // 2436
    EXPECT_NEAR(r.Hfluid, 2.0, 1e-12);
    EXPECT_NEAR(r.c0, 20 * std::sqrt(9.81 * 2.0), 1e-12);
    // Bottom wall far from the column is dry; within nLayers columns of it, it is wet.
    for (std::size_t i = 0; i < r.nWall; ++i) {
        const double x = r.particles.x[i][0], y = r.particles.x[i][1];
        if (y < 0 && x > 1.0 + 3 * 0.02) {
            EXPECT_DOUBLE_EQ(r.particles.rho[i], 1000.0);
        }
        if (y < 0 && x > 1.0 && x < 1.0 + 3 * 0.02) {
            EXPECT_GT(r.particles.rho[i], 1000.0);
        }
    }
    // Default domain: wall particles' bounds grown by the support 2h.
    const double grow = 2 * 1.3 * 0.02;
    EXPECT_NEAR(r.domain.min[0], -0.05 - grow, 1e-12);
    EXPECT_NEAR(r.domain.max[1], 4.05 + grow, 1e-12);
    EXPECT_FALSE(r.domainGiven);
}

TEST(Hydrostatic, givenC0AndSidewaysGravity) {
    PreProcessSettings pre;
    pre.dp = 0.1;
    pre.walls = {boxWall("tank", {0, 0, 0}, {1, 1, 0})};
    pre.fluids = {boxFluid("a", {0, 0, 0}, {0.5, 1, 0})};
    PhysicalProperties ph = water(2);
    ph.gravity = {-9.81, 0, 0};   // "down" is -x: columns are rows
    ph.equationOfState.c0Auto = false;
    ph.equationOfState.c0 = 50;
    auto r = buildInitialParticles<2>(pre, ph, Schemes{});
    EXPECT_EQ(r.verticalAxis, 0);
    EXPECT_DOUBLE_EQ(r.c0, 50.0);
    EXPECT_NEAR(r.Hfluid, 0.5, 1e-12);
    for (std::size_t i = r.nWall; i < r.particles.size(); ++i)
        EXPECT_NEAR(r.p[i], 1000 * 9.81 * (0.5 - r.particles.x[i][0]), 1e-6);

    ph.gravity = {-3, -4, 0};   // tilted: still a finite, compressed start
    auto t = buildInitialParticles<2>(pre, ph, Schemes{});
    for (std::size_t i = 0; i < t.particles.size(); ++i) {
        EXPECT_TRUE(std::isfinite(t.particles.rho[i]));
        EXPECT_GE(t.particles.rho[i], 1000.0);
    }
}

TEST(Domain, givenDomainMustHoldEveryParticle) {
    PreProcessSettings pre;
    pre.dp = 0.1;
    pre.walls = {boxWall("tank", {0, 0, 0}, {1, 1, 0})};
    pre.fluids = {fillBelow("water", 0.5)};
    pre.domainGiven = true;
    pre.domain.min = {-0.3, -0.3, 0};
    pre.domain.max = {1.3, 1.3, 0};
    auto r = buildInitialParticles<2>(pre, water(2), Schemes{});
    EXPECT_TRUE(r.domainGiven);
    EXPECT_DOUBLE_EQ(r.domain.min[0], -0.3);
    pre.domain.max = {1.3, 1.1, 0};
    EXPECT_THROW(buildInitialParticles<2>(pre, water(2), Schemes{}), InputError);
}

TEST(Errors, badInputThrowsInputError) {
    PreProcessSettings pre;
    pre.dp = 0.1;
    pre.walls = {boxWall("tank", {0, 0, 0}, {1, 1, 0})};
    pre.fluids = {fillBelow("water", 0.5)};

    PhysicalProperties noG = water(2);
    noG.gravity = {0, 0, 0};
    EXPECT_THROW(buildInitialParticles<2>(pre, noG, Schemes{}), InputError);   // c0 auto
    noG.equationOfState.c0Auto = false;
    noG.equationOfState.c0 = 20;
    auto r = buildInitialParticles<2>(pre, noG, Schemes{});   // no gravity, c0 given: rho0
    for (double rho : r.particles.rho) EXPECT_DOUBLE_EQ(rho, 1000.0);

    PreProcessSettings noFluid = pre;
    noFluid.fluids = {boxFluid("away", {5, 5, 0}, {6, 6, 0})};
    EXPECT_THROW(buildInitialParticles<2>(noFluid, water(2), Schemes{}), InputError);

    PreProcessSettings badBox = pre;
    badBox.walls[0].box.max = {1, -1, 0};
    try {
        buildInitialParticles<2>(badBox, water(2), Schemes{});
        FAIL() << "no error for min > max";
    } catch (const InputError& e) {
        EXPECT_EQ(e.key(), "walls.tank.box");
    }

    PreProcessSettings stl = pre;
    stl.walls[0].kind = "stl";
    EXPECT_THROW(buildInitialParticles<2>(stl, water(2), Schemes{}), InputError);

    PreProcessSettings thin = pre;
    thin.walls[0].box.max = {0.05, 1, 0};   // holds no lattice point across
    EXPECT_THROW(buildInitialParticles<2>(thin, water(2), Schemes{}), InputError);

    PreProcessSettings tiny = pre;
    tiny.dp = 1e-7;   // 10^7 points across
    EXPECT_THROW(buildInitialParticles<2>(tiny, water(2), Schemes{}), InputError);
}

TEST(Fluid, caseWithoutWallsFillsTheDomain) {
    PreProcessSettings pre;
    pre.dp = 0.1;
    pre.domainGiven = true;
    pre.domain.min = {0, 0, 0};
    pre.domain.max = {1, 1, 0};
    pre.fluids = {fillBelow("water", 0.5)};
    auto r = buildInitialParticles<2>(pre, water(2), Schemes{});
    EXPECT_EQ(r.nWall, 0u);
    EXPECT_EQ(r.nFluid, 50u);
    EXPECT_NEAR(r.particles.x[0][0], 0.05, 1e-12);
}
