// Free-surface detection by the divergence of position (adaptivity/FreeSurfaceDetection.h) and freeSurface
// refinement regions (RefinementRegions.h): in a tank of water at rest the free-surface particles
// are exactly the top row (walls fill the supports at the floor and the sides), a detached drop
// is free surface too, and a freeSurface region of band b refines exactly the rows within b of
// the top row.
#include "adaptivity/FreeSurfaceDetection.h"
#include "adaptivity/ResolutionAdapter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace sph;

namespace {

constexpr double kDp = 0.01;
constexpr int kNx = 40, kNy = 20;

// Water (i + 1/2, j + 1/2) dp, i < 40, j < 20, in a tank of 3 wall layers: floor below y = 0,
// side walls beyond x = 0 and x = 0.4 up to y = 0.3.
ParticleSet<2> tank() {
    ParticleSet<2> P;
    const double h = 1.3 * kDp, m = 1000 * kDp * kDp;
    std::int64_t id = 0;
    for (int j = -3; j < 30; ++j)
        for (int i = -3; i < kNx + 3; ++i) {
            const bool wall = j < 0 || i < 0 || i >= kNx;
            if (!wall && j >= kNy) continue;
            P.push_back(Vec<2>{{(i + 0.5) * kDp, (j + 0.5) * kDp}}, Vec<2>::zero(), 1000, m, h,
                        wall ? ParticleType::wall : ParticleType::fluid, id++);
        }
    return P;
}

} // namespace

TEST(FreeSurfaceDetection, FlatSurfaceRowIsFound) {
    ParticleSet<2> P = tank();
    const std::vector<Real> g = positionDivergence(P);
    double interior = 0, second = 10, top = 10, topMax = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != 0) continue;
        const double y = P.x[i][1];
        if (std::fabs(y - (kNy - 0.5) * kDp) < 1e-9) {
            top = std::min(top, g[i]);
            topMax = std::max(topMax, g[i]);
        } else if (std::fabs(y - (kNy - 1.5) * kDp) < 1e-9) {
            second = std::min(second, g[i]);
        } else {
            interior = std::max(interior, std::fabs(g[i] - 2) / 2);
        }
    }
    std::cout << "div r: interior within " << interior << " of 2 (relative), second row >= " << second << ", top row "
              << top << " .. " << topMax << "\n";
    const double threshold = 2 * kFreeSurfaceDivergenceFraction;
    EXPECT_LT(interior, 0.05);
    // measured: second row >= 1.87, surface row <= 1.46 against the threshold 1.66
    EXPECT_GT(second, threshold + 0.15);
    EXPECT_LT(topMax, threshold - 0.15);
    const auto s = freeSurfaceParticles(P);
    ASSERT_EQ(s.size(), std::size_t(kNx));
    for (const auto& x : s) EXPECT_NEAR(x[1], (kNy - 0.5) * kDp, 1e-12);
    // a drop above the surface is free surface as well
    P.push_back(Vec<2>{{0.2, 0.26}}, Vec<2>::zero(), 1000, 1000 * kDp * kDp, 1.3 * kDp, ParticleType::fluid, 99999);
    EXPECT_EQ(freeSurfaceParticles(P).size(), std::size_t(kNx + 1));
}

TEST(FreeSurfaceDetection, FreeSurfaceRegionRefinesTheBand) {
    ParticleSet<2> P = tank();
    RefinementSettings set;
    set.maxLevel = 1;
    RefinementRegion r;
    r.name = "top";
    r.kind = "freeSurface";
    r.distance = 0.035;   // the band: rows 19, 18, 17, 16 (distances 0, dp, 2 dp, 3 dp from the top row)
    r.level = 1;
    set.regions.push_back(r);
    set.stencil = "square";
    ResolutionAdapter<2> a(set, KernelType::wendlandC2, 1.3 * kDp, 2.6 * kDp, 1000 * kDp * kDp);
    const AdaptCounts c = a.adapt(P, 0, {});
    EXPECT_EQ(c.splits, std::size_t(4 * kNx));
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != 0) continue;
        if (P.level[i] == 1) EXPECT_GT(P.x[i][1], (kNy - 4.5) * kDp - 0.003) << P.x[i][1];
        else EXPECT_LE(P.x[i][1], (kNy - 4.5) * kDp + 1e-12) << P.x[i][1];
    }
}
