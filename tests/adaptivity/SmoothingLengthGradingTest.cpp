// The graded target smoothing length (SmoothingLengthGrading.h): on a two-resolution lattice
// (coarse base particles next to square-stencil daughters) the lattice envelope agrees with the
// exact envelope max_j (h_v,j - g |x_i - x_j|) computed by brute force within the chamfer and
// interpolation bounds, never falls below a particle's own volume h, reaches it far from the
// coarse particles, does not depend on the particle order (restarts and thread counts), and
// after relaxation the h of neighbours differs by the bounded ratio instead of the factor 2 of
// the ungraded target.
#include "adaptivity/ParticleSplitting.h"
#include "adaptivity/SmoothingLengthGrading.h"
#include "adaptivity/SmoothingLengthRelaxation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

using namespace sph;

namespace {

constexpr double kDp = 0.01, kH0 = 1.3 * kDp;

// n x n lattice (n^3 in 3-D) of base particles, a floor row of walls; the particles with
// x > xSplit are split with the stencil (square 2-D, icosahedron 3-D).
template <int D>
ParticleSet<D> twoResolutions(int n, double xSplit, StencilType stencil, double m0) {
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
                const ParticleType t = j == 0 ? ParticleType::wall : ParticleType::fluid;
                P.push_back(x, Vec<D>::zero(), 1000, m0, kH0, t, id++);
            }
    std::vector<std::uint8_t> split(P.size(), 0);
    for (std::size_t i = 0; i < P.size(); ++i)
        split[i] = P.type[i] == static_cast<std::uint8_t>(ParticleType::fluid) && P.x[i][0] > xSplit;
    std::int64_t nextId = id;
    splitParticles(P, split, makeSplittingPlan(stencil), nextId);
    return P;
}

// max_j (h_v,j - g |x_i - x_j|) by brute force over every particle.
template <int D>
double exactEnvelope(const ParticleSet<D>& P, std::size_t i, double m0, double g) {
    double best = 0;
    for (std::size_t j = 0; j < P.size(); ++j)
        best = std::max(best, volumeSmoothingLength(P, j, kH0, 1 / m0) - g * std::sqrt(norm2(P.x[i] - P.x[j])));
    return std::max(best, volumeSmoothingLength(P, i, kH0, 1 / m0));
}

template <int D>
void checkAgainstBruteForce(StencilType stencil, double chamferExcess) {
    const double m0 = 1000 * std::pow(kDp, D);
    const int n = D == 2 ? 40 : 10;
    const ParticleSet<D> P = twoResolutions<D>(n, 0.3 * n * kDp, stencil, m0);
    const double g = kSmoothingLengthGradient;
    SmoothingLengthGrading<D> grading;
    std::vector<Real> hT;
    grading.targets(P, kH0, m0, g, hT);
    ASSERT_EQ(hT.size(), P.size());

    double hvMin = kH0;
    for (std::size_t i = 0; i < P.size(); ++i) hvMin = std::min(hvMin, volumeSmoothingLength(P, i, kH0, 1 / m0));
    // The lattice envelope lies below the exact one by at most the chamfer excess over the
    // reach (h0 - h_v,min)/g and the seeding at cell corners (g dx sqrt(D)), above it by at most
    // the interpolation from corners within dx sqrt(D) (dx = h0/2): see SmoothingLengthGrading.h.
    const double dx = 0.5 * kH0;
    const double below = chamferExcess * (kH0 - hvMin) + 2 * g * dx * std::sqrt(double(D));
    const double above = g * dx * std::sqrt(double(D)) + 1e-15;
    std::size_t relaxed = 0, atOwn = 0;
    double worstBelow = 0, worstAbove = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (!relaxesSmoothingLength(P, i, kH0)) {
            EXPECT_EQ(hT[i], P.h[i]) << i;   // base particles and walls: their own h, untouched
            continue;
        }
        ++relaxed;
        const double own = volumeSmoothingLength(P, i, kH0, 1 / m0);
        EXPECT_GE(hT[i], own) << i;
        const double e = exactEnvelope(P, i, m0, g);
        worstBelow = std::max(worstBelow, e - hT[i]);
        worstAbove = std::max(worstAbove, hT[i] - e);
        if (e == own) atOwn += hT[i] == own;   // beyond every cone: exactly the volume h
    }
    std::printf("%d-D: %zu relaxed, lattice envelope below the exact one by <= %.3f h0 (bound %.3f), above by <= %.3f h0 (bound %.3f)\n",
                D, relaxed, worstBelow / kH0, below / kH0, worstAbove / kH0, above / kH0);
    EXPECT_GT(relaxed, P.size() / 2);
    EXPECT_LE(worstBelow, below);
    EXPECT_LE(worstAbove, above);
    EXPECT_GT(atOwn, 0u);   // the region's far side is beyond the reach of the coarse cones
    // The envelope is not the ungraded volume h: the daughters nearest to the coarse part stand
    // within dp of a coarse particle, so their target is at least h0 - g dp (less the lattice's
    // shortfall), against h_v <= h0/2 (square) or 0.54 h0 (icosahedron centre).
    double nearCoarse = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (relaxesSmoothingLength(P, i, kH0)) nearCoarse = std::max(nearCoarse, double(hT[i]));
    EXPECT_GT(nearCoarse, kH0 - g * kDp - below);
    EXPECT_GT(nearCoarse, 0.8 * kH0);
}

} // namespace

TEST(SmoothingLengthGrading, MatchesTheExactEnvelope2D) {
    // 2-D chamfer with steps 1 and sqrt(2): at most 8.3 % longer than the Euclidean distance.
    checkAgainstBruteForce<2>(StencilType::Square, 0.083);
}

TEST(SmoothingLengthGrading, MatchesTheExactEnvelope3D) {
    // 3-D chamfer with steps 1, sqrt(2), sqrt(3): at most 13 % longer.
    checkAgainstBruteForce<3>(StencilType::Icosahedron, 0.13);
}

// The targets are a function of the particles, not of their order: a shuffled set gives the
// same target to every particle (matched by id), bit for bit.
TEST(SmoothingLengthGrading, IndependentOfParticleOrder) {
    const double m0 = 1000 * kDp * kDp;
    const ParticleSet<2> P = twoResolutions<2>(30, 0.12, StencilType::Square, m0);
    std::vector<std::size_t> perm(P.size());
    std::iota(perm.begin(), perm.end(), 0);
    std::mt19937 rng(7);
    std::shuffle(perm.begin(), perm.end(), rng);
    ParticleSet<2> Q;
    for (std::size_t k : perm) Q.push_back(P.x[k], P.v[k], P.rho[k], P.mass[k], P.h[k], ParticleType(P.type[k]), P.id[k], P.level[k]);
    SmoothingLengthGrading<2> a, b;
    std::vector<Real> hP, hQ;
    a.targets(P, kH0, m0, 0.2, hP);
    b.targets(Q, kH0, m0, 0.2, hQ);
    for (std::size_t k = 0; k < perm.size(); ++k) {
        ASSERT_EQ(hQ[k], hP[perm[k]]) << k;
    }
}

// After relaxing to the graded target, the h of two interacting particles (closer than the
// larger support 2 max(h_i, h_j)) differ by at most 1/(1 - 2 g') with g' the lattice slope
// (<= 1.083 g plus interpolation): 1.9 for g = 0.2 (1.64 measured). The ungraded
// target, checked on the same particles, has the factor 2 jump this removes.
TEST(SmoothingLengthGrading, RelaxedNeighboursDifferByABoundedRatio) {
    const double m0 = 1000 * kDp * kDp;
    ParticleSet<2> P = twoResolutions<2>(30, 0.12, StencilType::Square, m0);
    ParticleSet<2> U = P;
    const ParticleSet<2> P0 = P;
    SmoothingLengthGrading<2> grading;
    std::vector<Real> hT;
    const double c0 = 40, tau = kSmoothingLengthRelaxation * kH0 / c0, dt = 0.2 * kH0 / c0;
    for (int s = 0; s < 1000; ++s) {   // 40 tau: every h at its target to round-off
        grading.targets(P, kH0, m0, 0.2, hT);
        relaxSmoothingLengthsTowards(P, hT, dt, tau, kH0);
        relaxSmoothingLengths(U, dt, tau, kH0, m0);
    }
    auto worstRatio = [](const ParticleSet<2>& S) {
        double worst = 1;
        for (std::size_t i = 0; i < S.size(); ++i)
            for (std::size_t j = 0; j < S.size(); ++j) {
                const double hMax = std::max(S.h[i], S.h[j]), hMin = std::min(S.h[i], S.h[j]);
                if (norm2(S.x[i] - S.x[j]) < 4 * hMax * hMax) worst = std::max(worst, hMax / hMin);
            }
        return worst;
    };
    const double graded = worstRatio(P), ungraded = worstRatio(U);
    std::printf("largest h ratio of interacting particles: graded %.3f, ungraded %.3f\n", graded, ungraded);
    EXPECT_LE(graded, 1.9);
    EXPECT_GT(ungraded, 1.99);   // h0 next to h0/2
    for (std::size_t i = 0; i < P.size(); ++i) {   // only h moves
        EXPECT_EQ(P.mass[i], P0.mass[i]);
        EXPECT_EQ(P.x[i][0], P0.x[i][0]);
        EXPECT_EQ(P.x[i][1], P0.x[i][1]);
        if (!relaxesSmoothingLength(P0, i, kH0)) {
            EXPECT_EQ(P.h[i], P0.h[i]);
        }
    }
}
