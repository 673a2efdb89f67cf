// Relaxation of split and merged smoothing lengths (SmoothingLengthRelaxation.h): after
// splitting, a daughter's h goes from alpha h towards h0 (m_k/m0)^(1/D) as the exact exponential
// h_T + (h(0) - h_T) exp(-t/tau) (the update is the exact solution of dh/dt = (h_T - h)/tau over
// each step, so the steps compose to round-off), the mass and every other field stay as they
// are, and particles never split or merged keep h0 bit for bit.
#include "adaptivity/ParticleCoalescing.h"
#include "adaptivity/ParticleSplitting.h"
#include "adaptivity/SmoothingLengthRelaxation.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sph;

namespace {

constexpr double kDp = 0.01, kH0 = 1.3 * kDp;

template <int D>
ParticleSet<D> lattice(int n, double m0) {
    ParticleSet<D> P;
    int id = 0;
    const int nz = D == 3 ? n : 1;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                Vec<D> x{};
                x[0] = (i + 0.5) * kDp;
                x[1] = (j + 0.5) * kDp;
                if constexpr (D == 3) x[2] = (k + 0.5) * kDp;
                // the first row is a DBC wall: walls are never relaxed
                const ParticleType t = j == 0 ? ParticleType::wall : ParticleType::fluid;
                P.push_back(x, Vec<D>::zero(), 1000, m0, kH0, t, id++);
            }
    return P;
}

// Splits every other fluid particle, relaxes for `steps` steps of dt and checks every particle
// against the analytic exponential.
template <int D>
void checkSplitDaughters(StencilType type) {
    const double m0 = 1000 * std::pow(kDp, D);
    ParticleSet<D> P = lattice<D>(D == 2 ? 12 : 6, m0);
    std::vector<std::uint8_t> split(P.size(), 0);
    for (std::size_t i = 0; i < P.size(); ++i)
        split[i] = P.type[i] == static_cast<std::uint8_t>(ParticleType::fluid) && i % 2 == 0;
    const SplittingPlan plan = makeSplittingPlan(type);
    std::int64_t nextId = static_cast<std::int64_t>(P.size());
    splitParticles(P, split, plan, nextId);
    const ParticleSet<D> P0 = P;

    const double c0 = 40, tau = kSmoothingLengthRelaxation * kH0 / c0, dt = 0.2 * kH0 / c0;
    const int steps = 60;   // 2.4 tau
    Real left = 0;
    for (int s = 0; s < steps; ++s) left = relaxSmoothingLengths(P, dt, tau, kH0, m0);
    const double decay = std::exp(-steps * dt / tau);
    double worst = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        EXPECT_EQ(P.mass[i], P0.mass[i]);
        EXPECT_EQ(P.x[i][0], P0.x[i][0]);
        if (P0.level[i] == 0) {   // walls and the mothers not split: h0 exactly
            EXPECT_EQ(P.h[i], kH0) << i;
            continue;
        }
        const double hT = kH0 * std::pow(P.mass[i] / m0, 1.0 / D);
        const double expected = hT + (P0.h[i] - hT) * decay;
        // 60 exponential factors multiplied: a few ulps each (1e-13 relative is 450 ulps)
        EXPECT_NEAR(P.h[i], expected, 1e-13 * kH0) << i;
        worst = std::max(worst, std::fabs(P.h[i] - hT) / kH0);
    }
    EXPECT_NEAR(left, worst, 1e-15);
    EXPECT_GT(left, 0);   // 2.4 tau: 9 % of the initial gap is left
}

} // namespace

// Square: 4 daughters of m/4, h_T = h0/2 (h/spacing back to hOverDp at spacing dp/2).
TEST(SmoothingLengthRelaxation, SquareDaughtersRelaxToHalfTheBaseH) {
    checkSplitDaughters<2>(StencilType::Square);
}
// Hexagonal (centre 53 % of the mass, vertices 7.8 %): each daughter to its own mass's h.
TEST(SmoothingLengthRelaxation, HexagonalDaughtersRelaxToTheirMassesH) {
    checkSplitDaughters<2>(StencilType::Hexagonal);
}
TEST(SmoothingLengthRelaxation, IcosahedronDaughtersRelaxToTheirMassesH) {
    checkSplitDaughters<3>(StencilType::Icosahedron);
}

// After many relaxation times h equals h_T to round-off; a merged pair of two daughters of m/4
// (h from zero density error at the centre) relaxes to h0 (1/2)^(1/2).
TEST(SmoothingLengthRelaxation, MergedParticleReachesItsVolumeH) {
    const double m0 = 1000 * kDp * kDp;
    ParticleSet<2> P;
    P.push_back(Vec<2>{{0.1, 0.1}}, Vec<2>::zero(), 1000, m0 / 4, 0.9 * kH0, ParticleType::fluid, 0, 1);
    P.push_back(Vec<2>{{0.1 + 0.5 * kDp, 0.1}}, Vec<2>::zero(), 1000, m0 / 4, 0.9 * kH0, ParticleType::fluid, 1, 1);
    std::vector<std::uint8_t> cand(2, 1);
    CoalescingOptions opt;
    opt.baseMass = m0;
    opt.daughters = 4;
    std::int64_t nextId = 2;
    ASSERT_EQ(coalesceParticles(P, cand, opt, nextId).pairs, 1u);
    ASSERT_EQ(P.size(), 1u);
    const double hMerged = P.h[0];
    const double tau = 1e-3, dt = 1e-4;
    relaxSmoothingLengths(P, dt, tau, kH0, m0);
    const double hT = kH0 * std::sqrt(0.5);
    EXPECT_NEAR(P.h[0], hT + (hMerged - hT) * std::exp(-0.1), 1e-15);
    for (int s = 1; s < 400; ++s) relaxSmoothingLengths(P, dt, tau, kH0, m0);   // 40 tau: e^-40
    EXPECT_NEAR(P.h[0], hT, 1e-14);
    EXPECT_EQ(P.mass[0], m0 / 2);
}
