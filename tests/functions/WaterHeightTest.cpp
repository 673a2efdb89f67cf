// waterHeight (still level within dp/2, dry floor, hL) and surgeFront on known sets.

#include "FunctionTestSupport.h"

#include "core/InputError.h"
#include "functions/Locations.h"
#include "functions/SurgeFront.h"
#include "functions/WaterHeight.h"

#include <gtest/gtest.h>

using namespace sphtest;

namespace {

template <int D>
Vector3 up(const FunctionContext& c) {
    FunctionObjectSpec s;
    s.name = "gauges";
    s.type = "waterHeight";
    return upDirection(s, c);
}

} // namespace

TEST(WaterHeight, StillLevelWithinHalfASpacing2D) {
    for (double H : {0.6, 0.32, 0.06}) {   // deep, shallower, a thin layer (3 dp)
        Tank<2> t;
        t.H = H;
        const auto P = t.build();
        const auto ctx = t.context(freshDir("still2d"));
        SampleInput<2> in(P, ctx);
        for (double x : {0.1, 0.5, 0.93}) {
            const SurfaceAtLine r = findSurface(in, {x, 0.3, 0}, up<2>(ctx));
            EXPECT_NEAR(r.floor, 0.0, 1e-12) << x;
            EXPECT_NEAR(r.hB, H, 0.5 * t.dp) << "H " << H << " x " << x;
            EXPECT_NEAR(r.hL, r.hB - 0.3, 1e-12);                   // above the location y = 0.3
            EXPECT_NEAR(r.position[0], x, 1e-12);
            EXPECT_NEAR(r.position[1], r.surface, 1e-12);
        }
        // Beside the column the floor is dry: the surface is the floor.
        const SurfaceAtLine dry = findSurface(in, {1.5, 0, 0}, up<2>(ctx));
        EXPECT_NEAR(dry.hB, 0.0, 0.5 * t.dp) << H;
        EXPECT_GE(dry.hB, 0.0);
    }
}

TEST(WaterHeight, StillLevelWithinHalfASpacing3D) {
    Tank<3> t;
    t.dp = 0.04;
    t.L = 0.8;
    t.fluidL = 0.5;
    t.Wy = 0.4;
    t.H = 0.32;
    t.top = 0.6;
    const auto P = t.build();
    const auto ctx = t.context(freshDir("still3d"));
    SampleInput<3> in(P, ctx);
    for (double x : {0.1, 0.25, 0.4}) {
        const SurfaceAtLine r = findSurface(in, {x, 0.2, 0.0}, up<3>(ctx));
        EXPECT_NEAR(r.hB, t.H, 0.5 * t.dp) << x;
    }
    EXPECT_NEAR(findSurface(in, {0.7, 0.2, 0.0}, up<3>(ctx)).hB, 0.0, 0.5 * t.dp);
}

TEST(WaterHeight, NeedsGravityAndLocationsInsideTheDomain) {
    Tank<2> t;
    auto ctx = t.context(freshDir("gravity"));
    FunctionObjectSpec s;
    s.name = "gauges";
    s.type = "waterHeight";
    s.locations = {{0.5, 99.0, 0}};          // the vertical coordinate is ignored
    EXPECT_NO_THROW(WaterHeight<2>(s, ctx));
    s.locations = {{-3.0, 0.0, 0}};
    EXPECT_THROW(WaterHeight<2>(s, ctx), InputError);
    s.locations = {{0.5, 0.0, 0}};
    ctx.gravity = {0, 0, 0};
    EXPECT_THROW(WaterHeight<2>(s, ctx), InputError);
}

TEST(SurgeFront, LeadingEdgeOnTheFloor) {
    Tank<2> t;
    t.fluidL = 1.0;
    auto P = t.build();
    const auto ctx = t.context(freshDir("front"));
    const Vector3 upv{0, 1, 0};
    // The column alone: its right face.
    EXPECT_NEAR(surgeFrontPosition(P, t.hOverDp, upv), 1.0, 1e-12);
    // A tongue two particles thick running out to x = 1.6 along the floor...
    const double m = kRho0 * t.dp * t.dp, h = t.hOverDp * t.dp;
    for (int i = 0; i < 30; ++i)
        for (int k = 0; k < 2; ++k)
            P.push_back(Vec<2>{{1.0 + (i + 0.5) * t.dp, (k + 0.5) * t.dp}}, Vec<2>::zero(), kRho0, m, h,
                        ParticleType::fluid, 100000 + i * 2 + k);
    EXPECT_NEAR(surgeFrontPosition(P, t.hOverDp, upv), 1.6, 1e-12);
    // ...a droplet flying ahead of it (3 dp above the floor) does not count...
    P.push_back(Vec<2>{{1.9, 3 * t.dp}}, Vec<2>::zero(), kRho0, m, h, ParticleType::fluid, 200000);
    EXPECT_NEAR(surgeFrontPosition(P, t.hOverDp, upv), 1.6, 1e-12);
    // ...nor do wall particles; without fluid there is no front.
    ParticleSet<2> walls;
    walls.push_back(Vec<2>{{1.0, -0.01}}, Vec<2>::zero(), kRho0, m, h, ParticleType::wall, 0);
    EXPECT_TRUE(std::isnan(surgeFrontPosition(walls, t.hOverDp, upv)));
}
