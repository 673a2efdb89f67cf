// distanceTo refinement regions (adaptivity/RefinementRegions.h): the region is the set of
// points within `distance` of a patch's surface points s_i = x_i + o_i, rebuilt from the current
// particle positions at every adapt pass. Checked against the analytic distance to a flat floor
// (within the sampling bound dp^2 / (8 d)), against a patch that moves (the region follows it),
// and through the adapt step (what splits is what lies within the distance, and the wall
// clearance still holds the first row).
#include "adaptivity/RefinementRegions.h"
#include "adaptivity/ResolutionAdapter.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sph;

namespace {

constexpr double kDp = 0.01;

// A floor patch: 3 rows of wall particles under y = 0 for x in [0, 0.6] (ids 0..179), offsets to
// the face (0, (k + 1/2) dp), and a 10 x 10 block of body particles (ids 1000..1099) centred on c.
struct Scene {
    ParticleSet<2> P;
    std::vector<Vec<2>> offset;
};

Scene scene(Vec<2> c) {
    Scene s;
    const double h = 1.3 * kDp, m = 1000 * kDp * kDp;
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 60; ++i) {
            s.P.push_back(Vec<2>{{(i + 0.5) * kDp, -(k + 0.5) * kDp}}, Vec<2>::zero(), 1000, m, h, ParticleType::wall,
                          k * 60 + i);
            s.offset.push_back(Vec<2>{{0, (k + 0.5) * kDp}});
        }
    for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 10; ++i)
            s.P.push_back(Vec<2>{{c[0] + (i - 4.5) * kDp, c[1] + (j - 4.5) * kDp}}, Vec<2>::zero(), 1000, m, h,
                          ParticleType::body, 1000 + j * 10 + i);
    return s;
}

RefinementRegion distanceRegion(long long first, long long count, double d, int level) {
    RefinementRegion r;
    r.name = "near";
    r.kind = "distanceTo";
    r.target = "patch";
    r.distance = d;
    r.targetFirst = first;
    r.targetCount = count;
    r.level = level;
    return r;
}

} // namespace

TEST(RefinementRegions, DistanceToAFloorMatchesTheAnalyticDistance) {
    Scene s = scene(Vec<2>{{5, 5}});   // the body far away
    const double d = 0.1;
    RefinementRegions<2> R({distanceRegion(0, 180, d, 1)});
    R.setSurfaceOffsets(s.offset);
    R.updateSurfaces(s.P, 0.026);
    EXPECT_EQ(R.surfacePoints(0).size(), 180u);
    for (const auto& p : R.surfacePoints(0)) EXPECT_NEAR(p[1], 0, 1e-15);   // on the face y = 0
    // The cloud samples the face every dp: the region is {y <= d} up to dp^2/(8 d) = 1.25e-4 m.
    const double slack = kDp * kDp / (8 * d);
    int checked = 0;
    for (double x = 0.05; x <= 0.55; x += 0.00137)
        for (double y : {0.0, 0.03, d - slack - 1e-6, d + 1e-9, 0.13, 0.3}) {
            const int expect = y <= d - slack ? 1 : 0;
            EXPECT_EQ(R.targetLevel(Vec<2>{{x, y}}, 0, 0), expect) << x << " " << y;
            ++checked;
        }
    EXPECT_GT(checked, 2000);
    // with the hysteresis margin the region grows by the margin
    EXPECT_EQ(R.targetLevel(Vec<2>{{0.3, d + 0.02}}, 0, 0.026), 1);
    EXPECT_EQ(R.targetLevel(Vec<2>{{0.3, d + 0.03}}, 0, 0.026), 0);
    // beyond the ends of the patch the distance is to its end points
    EXPECT_EQ(R.targetLevel(Vec<2>{{0.6 + 0.09, 0.0}}, 0, 0), 1);
    EXPECT_EQ(R.targetLevel(Vec<2>{{0.6 + 0.11, 0.0}}, 0, 0), 0);
}

TEST(RefinementRegions, DistanceToFollowsAMovingPatch) {
    Scene s = scene(Vec<2>{{0.2, 0.4}});
    RefinementRegions<2> R({distanceRegion(1000, 100, 0.05, 2)});   // the block, no offsets: its particle centres
    R.updateSurfaces(s.P, 0);
    const Vec<2> atOld{{0.2 + 0.045 + 0.04, 0.4}}, atNew{{0.5 + 0.045 + 0.04, 0.4}};
    EXPECT_EQ(R.targetLevel(atOld, 0, 0), 2);
    EXPECT_EQ(R.targetLevel(atNew, 0, 0), 0);
    for (std::size_t i = 0; i < s.P.size(); ++i)
        if (s.P.type[i] == std::uint8_t(ParticleType::body)) s.P.x[i][0] += 0.3;
    R.updateSurfaces(s.P, 0);   // evaluated from the current positions
    EXPECT_EQ(R.targetLevel(atOld, 0, 0), 0);
    EXPECT_EQ(R.targetLevel(atNew, 0, 0), 2);
    // a box region and a distance region together: the highest level wins
    RefinementRegion box;
    box.box.min = {0, 0, 0};
    box.box.max = {1, 1, 0};
    box.level = 1;
    RefinementRegions<2> R2({box, distanceRegion(1000, 100, 0.05, 2)});
    R2.updateSurfaces(s.P, 0);
    EXPECT_EQ(R2.targetLevel(atOld, 0, 0), 1);
    EXPECT_EQ(R2.targetLevel(atNew, 0, 0), 2);
}

TEST(RefinementRegions, AdaptSplitsWhatLiesWithinTheDistanceOfTheFloor) {
    Scene s = scene(Vec<2>{{5, 5}});
    const double h = 1.3 * kDp, m = 1000 * kDp * kDp, d = 0.08;
    std::int64_t id = 5000;
    for (int j = 0; j < 20; ++j)
        for (int i = 0; i < 60; ++i)
            s.P.push_back(Vec<2>{{(i + 0.5) * kDp, (j + 0.5) * kDp}}, Vec<2>::zero(), 1000, m, h, ParticleType::fluid, id++);
    RefinementSettings set;
    set.maxLevel = 1;
    set.regions.push_back(distanceRegion(0, 180, d, 1));
    set.stencil = "square";
    ResolutionAdapter<2> a(set, KernelType::wendlandC2, h, 2 * h, m);
    std::vector<std::int64_t> ids;
    std::vector<Vec<2>> x, n;
    std::vector<Real> dist;
    for (std::size_t i = 0; i < s.P.size(); ++i)
        if (s.P.type[i] == std::uint8_t(ParticleType::wall)) {
            ids.push_back(s.P.id[i]);
            x.push_back(s.P.x[i]);
            n.push_back(Vec<2>{{0, 1}});
            dist.push_back(s.offset[std::size_t(s.P.id[i])][1]);
        }
    a.setWalls(ids, x, n, dist, kDp, Vec<2>{{-0.05, -0.05}}, Vec<2>{{0.65, 0.25}});
    const AdaptCounts c = a.adapt(s.P, 0, {});
    // rows j = 0..7 have y = (j + 1/2) dp <= 0.08 (row 7: 0.075); row 0 is held by the wall
    // clearance (SplittingWallClearance.h), rows 1..7 split: 7 x 60 mothers
    EXPECT_EQ(c.splits, 420u);
    EXPECT_EQ(c.heldAtWall, 60u);
    for (std::size_t i = 0; i < s.P.size(); ++i) {
        if (s.P.type[i] != std::uint8_t(ParticleType::fluid)) continue;
        if (s.P.level[i] == 1) EXPECT_LT(s.P.x[i][1], 0.075 + 0.003);   // daughters within eps h / sqrt 2 of a mother
        else EXPECT_TRUE(s.P.x[i][1] < kDp || s.P.x[i][1] > d) << s.P.x[i][1];
    }
    // nothing coalesces inside the region on the next pass, nothing more splits
    const AdaptCounts again = a.adapt(s.P, 0.01, {});
    EXPECT_EQ(again.splits, 0u);
    EXPECT_EQ(again.merges, 0u);
}
