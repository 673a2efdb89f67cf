// Wall clearance at splitting (adaptivity/SplittingWallClearance.h): next to a DBC floor a
// mother splits only if every daughter stays at least half its level's mean spacing from the
// wall surface. The scene is a fluid lattice on a flat floor (3 wall rows below y = 0, normals
// +y, distances to the face (k + 1/2) dp), so the signed distance is phi = y exactly and the
// expected outcome follows from the stencil geometry alone.
#include "adaptivity/ResolutionAdapter.h"
#include "adaptivity/SplittingWallClearance.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sph;

namespace {

constexpr double kDp = 0.01;

template <int D>
struct Scene {
    ParticleSet<D> P;
    std::vector<std::int64_t> wallId;
    std::vector<Vec<D>> wallX, normal;
    std::vector<Real> distance;
    Vec<D> lo, hi;
};

// nx (x ny in 3-D) columns of nz fluid rows at ((i + 1/2) dp, ..., (k + 1/2) dp), floor rows below.
template <int D>
Scene<D> floorScene(int n, int rows) {
    Scene<D> s;
    const double h = 1.3 * kDp, m = 1000 * std::pow(kDp, D);
    std::int64_t id = 0;
    const int ny = D == 3 ? n : 1;
    for (int k = -3; k < rows; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = (k < 0 ? -3 : 0); i < (k < 0 ? n + 3 : n); ++i) {
                Vec<D> x{};
                x[0] = (i + 0.5) * kDp;
                if constexpr (D == 3) x[1] = (j + 0.5) * kDp;
                x[D - 1] = (k + 0.5) * kDp;
                if (k < 0) {
                    s.P.push_back(x, Vec<D>::zero(), 1000, m, h, ParticleType::wall, id++);
                    s.wallId.push_back(id - 1);
                    s.wallX.push_back(x);
                    Vec<D> nrm = Vec<D>::zero();
                    nrm[D - 1] = 1;
                    s.normal.push_back(nrm);
                    s.distance.push_back((-k - 0.5) * kDp);
                } else {
                    s.P.push_back(x, Vec<D>::zero(), 1000, m, h, ParticleType::fluid, id++);
                }
            }
    for (int a = 0; a < D; ++a) {
        s.lo[a] = -4 * kDp;
        s.hi[a] = (n + 4) * kDp;
    }
    return s;
}

template <int D>
RefinementSettings everywhere(const std::string& stencil) {
    RefinementSettings s;
    s.maxLevel = 1;
    RefinementRegion r;
    r.name = "all";
    r.box.min = {-1, -1, -1};
    r.box.max = {1, 1, 1};
    r.level = 1;
    s.regions.push_back(r);
    s.stencil = stencil;
    return s;
}

template <int D>
double lowestDaughter(const ParticleSet<D>& P) {
    double z = 1e30;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == std::uint8_t(ParticleType::fluid) && P.level[i] == 1) z = std::min(z, P.x[i][D - 1]);
    return z;
}

template <int D>
std::size_t countLevel(const ParticleSet<D>& P, int level) {
    std::size_t c = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        c += P.type[i] == std::uint8_t(ParticleType::fluid) && P.level[i] == level;
    return c;
}

} // namespace

TEST(SplittingWallClearance, ClearanceIsHalfTheLevelSpacing) {
    // square: spacing halves per level; hexagonal 7 daughters: dp/sqrt(7); icosahedron 13: dp/13^(1/3)
    EXPECT_DOUBLE_EQ(splittingWallClearance<2>(kDp, 4, 1), 0.25 * kDp);
    EXPECT_DOUBLE_EQ(splittingWallClearance<2>(kDp, 4, 2), 0.125 * kDp);
    EXPECT_NEAR(splittingWallClearance<2>(kDp, 7, 1), 0.5 * kDp / std::sqrt(7.0), 1e-15);
    EXPECT_NEAR(splittingWallClearance<3>(kDp, 13, 1), 0.5 * kDp / std::cbrt(13.0), 1e-15);
}

TEST(SplittingWallClearance, FirstRowOnAFloorIsHeldTheRestSplits2D) {
    for (const char* stencil : {"square", "hexagonal"}) {
        // Without the wall surface the first row splits: its lowest daughters land at
        // y = dp/2 - eps h |dir_y| (square 0.224 dp, hexagonal -0.063 dp: inside the wall),
        // closer to the wall than the clearance. This is the behaviour the test guards against.
        {
            Scene<2> s = floorScene<2>(40, 10);
            ResolutionAdapter<2> a(everywhere<2>(stencil), KernelType::wendlandC2, 1.3 * kDp, 2.6 * kDp, 1000 * kDp * kDp);
            const AdaptCounts c = a.adapt(s.P, 0, {});
            EXPECT_EQ(c.splits, 400u) << stencil;
            EXPECT_LT(lowestDaughter(s.P), splittingWallClearance<2>(kDp, a.plan().stencil.size(), 1)) << stencil;
        }
        Scene<2> s = floorScene<2>(40, 10);
        ResolutionAdapter<2> a(everywhere<2>(stencil), KernelType::wendlandC2, 1.3 * kDp, 2.6 * kDp, 1000 * kDp * kDp);
        a.setWalls(s.wallId, s.wallX, s.normal, s.distance, kDp, s.lo, s.hi);
        const double c1 = a.wallClearance(1);
        const double m0 = 1000 * kDp * kDp * 400;
        const AdaptCounts c = a.adapt(s.P, 0, {});
        // rows 1..9 split (their lowest daughters at 1.5 dp - eps h |dir_y| > c1), row 0 is held
        EXPECT_EQ(c.splits, 360u) << stencil;
        EXPECT_EQ(c.heldAtWall, 40u) << stencil;
        EXPECT_EQ(countLevel(s.P, 0), 40u) << stencil;
        EXPECT_GE(lowestDaughter(s.P), c1) << stencil;
        double m = 0;
        for (std::size_t i = 0; i < s.P.size(); ++i)
            if (s.P.type[i] == std::uint8_t(ParticleType::fluid)) m += s.P.mass[i];
        EXPECT_NEAR(m, m0, 1e-12 * m0) << stencil;
        // Once a held particle has moved away from the wall it splits at the next pass: lift
        // row 0 to y = 0.6 dp (square: lowest daughter 0.324 dp > 0.25 dp) or 0.9 dp
        // (hexagonal: 0.337 dp > 0.189 dp).
        const double lift = std::string(stencil) == "square" ? 0.1 * kDp : 0.4 * kDp;
        for (std::size_t i = 0; i < s.P.size(); ++i)
            if (s.P.type[i] == std::uint8_t(ParticleType::fluid) && s.P.level[i] == 0) s.P.x[i][1] += lift;
        const AdaptCounts again = a.adapt(s.P, 0, {});
        EXPECT_EQ(again.splits, 40u) << stencil;
        EXPECT_EQ(again.heldAtWall, 0u) << stencil;
        EXPECT_EQ(countLevel(s.P, 0), 0u) << stencil;
        EXPECT_GE(lowestDaughter(s.P), c1) << stencil;
    }
}

TEST(SplittingWallClearance, FirstRowOnAFloorIsHeld3D) {
    Scene<3> s = floorScene<3>(8, 4);
    const double m = 1000 * kDp * kDp * kDp;
    ResolutionAdapter<3> a(everywhere<3>("icosahedron"), KernelType::wendlandC2, 1.3 * kDp, 2.6 * kDp, m);
    a.setWalls(s.wallId, s.wallX, s.normal, s.distance, kDp, s.lo, s.hi);
    const AdaptCounts c = a.adapt(s.P, 0, {});
    // icosahedron: lowest daughter 0.5 dp - 0.585 dp * 0.851 = 0.002 dp < c1 = 0.213 dp (row 0
    // held); row 1: 1.002 dp
    EXPECT_EQ(c.splits, 3u * 64u);
    EXPECT_EQ(c.heldAtWall, 64u);
    EXPECT_GE(lowestDaughter(s.P), a.wallClearance(1));
}

TEST(SplittingWallClearance, NoWallsMeansNoTest) {
    Scene<2> s = floorScene<2>(10, 3);
    ResolutionAdapter<2> a(everywhere<2>("square"), KernelType::wendlandC2, 1.3 * kDp, 2.6 * kDp, 1000 * kDp * kDp);
    a.setWalls({}, {}, {}, {}, kDp, s.lo, s.hi);
    EXPECT_TRUE(a.wallDistance().empty());
    EXPECT_EQ(a.wallClearance(1), 0.0);
    EXPECT_EQ(a.adapt(s.P, 0, {}).splits, 30u);
}
