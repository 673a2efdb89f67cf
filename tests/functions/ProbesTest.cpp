// probes: hydrostatic pressure by Shepard-normalised kernel interpolation, the no-data value,
// domain checks, and the bucket grid against a brute-force sum.

#include "FunctionTestSupport.h"

#include "core/InputError.h"
#include "functions/Probes.h"

#include <gtest/gtest.h>

#include <chrono>
#include <random>

using namespace sphtest;

namespace {

template <int D>
Vec<D> point(double x, double y, double z = 0) {
    Vec<D> p;
    p[0] = x;
    if (D == 2) p[1] = y;
    else { p[1] = y; p[2] = z; }
    return p;
}

template <int D>
void hydrostaticProbes(Tank<D> tank, const std::vector<double>& heights) {
    const auto P = tank.build();
    const auto ctx = tank.context(freshDir("hydro"));
    SampleInput<D> in(P, ctx);
    const double twoH = 2 * tank.hOverDp * tank.dp;
    for (double z : heights) {
        ASSERT_GE(z, twoH);
        ASSERT_LE(z, tank.H - twoH);
        const Vec<D> x = D == 2 ? point<D>(0.5 * tank.fluidL, z) : point<D>(0.5 * tank.fluidL, 0.5 * tank.Wy, z);
        const ProbeValues v = interpolateProbe(in, x);
        const double expected = kRho0 * kG * (tank.H - z);
        ASSERT_TRUE(v.valid()) << "z " << z << " Shepard " << v.shepard;
        EXPECT_NEAR(v.p, expected, 0.02 * expected) << "z = " << z;
        EXPECT_NEAR(v.shepard, 1.0, 0.05) << "z = " << z;
        EXPECT_NEAR(v.rho, hydrostaticRho(tank.B, tank.H - z), 0.02 * (v.rho - kRho0) + 1e-9);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(v.U[k], 0.0);
        EXPECT_NEAR(v.h, tank.hOverDp * tank.dp, 1e-12);
        EXPECT_EQ(v.level, 0.0);
    }
}

} // namespace

TEST(Probes, HydrostaticPressure2D) {
    Tank<2> t;   // 1 m x 0.6 m of water, dp 0.02
    hydrostaticProbes(t, {0.06, 0.1, 0.2, 0.3, 0.4, 0.5, 0.54});
}

TEST(Probes, HydrostaticPressure3D) {
    Tank<3> t;
    t.dp = 0.04;
    t.L = 0.8;
    t.fluidL = 0.8;
    t.Wy = 0.48;
    t.H = 0.6;
    t.top = 0.8;
    hydrostaticProbes(t, {0.12, 0.2, 0.3, 0.4, 0.48});
}

TEST(Probes, ProbeInAirOrNearTheSurfaceHasNoData) {
    Tank<2> t;
    const auto P = t.build();
    const auto ctx = t.context(freshDir("air"));
    SampleInput<2> in(P, ctx);
    for (double z : {0.8, t.H + 0.01}) {          // in air; just above the surface
        const ProbeValues v = interpolateProbe(in, point<2>(0.5, z));
        EXPECT_FALSE(v.valid()) << z;
        EXPECT_TRUE(std::isnan(v.p) && std::isnan(v.rho) && std::isnan(v.U[0]) && std::isnan(v.level)) << z;
    }
    // Dry floor beside the column: the walls do not count in the Shepard sum.
    EXPECT_FALSE(interpolateProbe(in, point<2>(1.5, 0.01)).valid());
    // At the wall face the fluid fills only half of the support: no data either.
    EXPECT_FALSE(interpolateProbe(in, point<2>(0.5, 0.0)).valid());
    // One kernel support (2h) away from the wall face there is data again.
    EXPECT_TRUE(interpolateProbe(in, point<2>(0.5, 2 * t.hOverDp * t.dp)).valid());
}

TEST(Probes, ProbeOutsideTheDomainIsAnInputErrorNamingFileFunctionAndLocation) {
    Tank<2> t;
    const auto ctx = t.context(freshDir("outside"));
    FunctionObjectSpec s;
    s.name = "wallProbes";
    s.type = "probes";
    s.fields = {"p"};
    s.locations = {{0.5, 0.1, 0}, {5.0, 0.25, 0}};
    s.line = 17;
    try {
        Probes<2> p(s, ctx);
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("controlDict:17"), std::string::npos) << m;
        EXPECT_NE(m.find("wallProbes"), std::string::npos) << m;
        EXPECT_NE(m.find("(5 0.25)"), std::string::npos) << m;
        EXPECT_NE(m.find("probe 1"), std::string::npos) << m;
        EXPECT_NE(m.find("outside the domain"), std::string::npos) << m;
    }
    EXPECT_FALSE(fs::exists(ctx.caseDir / "postProcessing"));
}

TEST(Probes, BucketGridGivesTheBruteForceSums) {
    // Random particles with random h (variable resolution) and random fields.
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(0, 1);
    ParticleSet<2> P;
    for (int i = 0; i < 3000; ++i) {
        Vec<2> x{{u(gen) * 2, u(gen)}}, v{{u(gen) - 0.5, u(gen) - 0.5}};
        const auto type = u(gen) < 0.8 ? ParticleType::fluid : ParticleType::wall;
        P.push_back(x, v, 1000 + 20 * u(gen), 4e-4 * (0.5 + u(gen)), 0.02 + 0.03 * u(gen), type, i,
                    static_cast<std::int8_t>(i % 3));
    }
    Tank<2> t;
    FunctionContext ctx = t.context(freshDir("brute"));
    for (auto kernel : {KernelType::wendlandC2, KernelType::cubicSpline, KernelType::quinticSpline}) {
        ctx.kernel = kernel;
        SampleInput<2> in(P, ctx);
        for (int q = 0; q < 50; ++q) {
            const Vec<2> x{{u(gen) * 2.2 - 0.1, u(gen) * 1.2 - 0.1}};
            double S = 0, p = 0, ux = 0, lvl = 0, hs = 0;
            for (std::size_t j = 0; j < P.size(); ++j) {
                if (P.type[j] != 0) continue;
                const double w = in.kernel.W(norm(x - P.x[j]), P.h[j]) * P.mass[j] / P.rho[j];
                S += w;
                p += w * in.pressure(P.rho[j]);
                ux += w * P.v[j][0];
                lvl += w * P.level[j];
                hs += w * P.h[j];
            }
            const ProbeValues v = interpolateProbe(in, x);
            EXPECT_NEAR(v.shepard, S, 1e-12 * std::max(1.0, S));
            if (S >= 0.5) {
                EXPECT_NEAR(v.p, p / S, 1e-9 * std::fabs(p / S) + 1e-9);
                EXPECT_NEAR(v.U[0], ux / S, 1e-12);
                EXPECT_NEAR(v.level, lvl / S, 1e-12);
                EXPECT_NEAR(v.h, hs / S, 1e-14);     // h in [0.02, 0.05]: round-off of a weighted mean
            } else {
                EXPECT_TRUE(std::isnan(v.p));
            }
        }
    }
}

TEST(Probes, TenProbesOver200kParticlesAreCheap) {
    // 2-D, 200 000 fluid particles (dp 0.005 on 2.5 m x 2 m) and 10 probes: one sample
    // (grid build + interpolation) must stay far below a solver step (~0.1 s at this size).
    Tank<2> t;
    t.dp = 0.005;
    t.L = 2.5;
    t.fluidL = 2.5;
    t.H = 2.0;
    t.top = 2.0;
    t.layers = 1;
    const auto P = t.build();
    ASSERT_GE(P.count(ParticleType::fluid), 200000u);
    const auto ctx = t.context(freshDir("perf"));
    const auto t0 = std::chrono::steady_clock::now();
    const int repeats = 5;
    double sum = 0;
    for (int r = 0; r < repeats; ++r) {
        SampleInput<2> in(P, ctx);
        for (int k = 0; k < 10; ++k) sum += interpolateProbe(in, point<2>(0.2 + 0.2 * k, 1.0)).p;
    }
    const double perSample =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats;
    std::cout << "[ timing ] 10 probes over " << P.count(ParticleType::fluid) << " fluid particles: "
              << perSample * 1e3 << " ms per sample\n";
    EXPECT_TRUE(std::isfinite(sum));
    EXPECT_LT(perSample, 0.25);
}
