// Particle splitting on many random mothers: mass, linear momentum, centre of mass and angular
// momentum conserved to round-off; daughters as specified (h, level, inherited v and rho, new
// unique ids); and the density error of the daughters actually created equals the tabulated
// E* of the stencil.
#include "adaptivity/ParticleSplitting.h"
#include "kernels/WendlandC2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

using namespace sph;

namespace {

template <int D>
ParticleSet<D> randomFluid(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    ParticleSet<D> P;
    for (int i = 0; i < n; ++i) {
        Vec<D> x, v;
        for (int k = 0; k < D; ++k) {
            x[k] = 0.5 * u(rng);
            v[k] = 2 * u(rng);
        }
        P.push_back(x, v, 1000 * (1 + 0.01 * u(rng)), 0.1 * (1.5 + u(rng)), 0.013 * (1.2 + 0.5 * u(rng)),
                    ParticleType::fluid, 3 * i, std::int8_t(i % 2));
    }
    return P;
}

// sum m, sum m v, sum m x, sum m x cross v (z component in 2-D, all three in 3-D).
template <int D>
struct Totals {
    Real m = 0;
    Vec<D> mv = Vec<D>::zero(), mx = Vec<D>::zero();
    Vec<3> L = Vec<3>::zero();
    Real scaleMv = 0, scaleMx = 0, scaleL = 0;   // sums of magnitudes, the round-off scale
};

template <int D>
Totals<D> totals(const ParticleSet<D>& P) {
    Totals<D> t;
    for (std::size_t i = 0; i < P.size(); ++i) {
        const Real m = P.mass[i];
        t.m += m;
        t.mv += m * P.v[i];
        t.mx += m * P.x[i];
        t.scaleMv += m * norm(P.v[i]);
        t.scaleMx += m * norm(P.x[i]);
        Vec<3> x = Vec<3>::zero(), v = Vec<3>::zero();
        for (int k = 0; k < D; ++k) {
            x[k] = P.x[i][k];
            v[k] = P.v[i][k];
        }
        const Vec<3> l{{x[1] * v[2] - x[2] * v[1], x[2] * v[0] - x[0] * v[2], x[0] * v[1] - x[1] * v[0]}};
        t.L += m * l;
        t.scaleL += m * norm(x) * norm(v);
    }
    return t;
}

template <int D>
void checkConservation(StencilType type) {
    ParticleSet<D> P = randomFluid<D>(2000, 17);
    std::vector<std::uint8_t> flag(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) flag[i] = i % 3 != 0;   // two thirds split
    const ParticleSet<D> before = P;
    const Totals<D> t0 = totals(P);
    const SplittingPlan plan = makeSplittingPlan(type);
    std::int64_t nextId = 3 * 2000;
    const std::size_t mothers = splitParticles(P, flag, plan, nextId);
    const int M = plan.stencil.size();
    ASSERT_EQ(P.size(), before.size() + mothers * (M - 1));
    EXPECT_EQ(nextId, 3 * 2000 + std::int64_t(mothers * M));
    const Totals<D> t1 = totals(P);
    // Round-off: the sums run over ~10^4 terms; 1e-13 relative to the sum of magnitudes is
    // about 1000 ulps, while a mis-weighted daughter would be off by ~1e-3 or more.
    EXPECT_NEAR(t1.m, t0.m, 1e-13 * t0.m);
    for (int k = 0; k < D; ++k) {
        EXPECT_NEAR(t1.mv[k], t0.mv[k], 1e-13 * t0.scaleMv) << k;
        EXPECT_NEAR(t1.mx[k], t0.mx[k], 1e-13 * t0.scaleMx) << k;
    }
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(t1.L[k], t0.L[k], 1e-13 * t0.scaleL) << k;
    // ids: unique, the unsplit keep theirs, daughters above the old maximum
    std::set<std::int64_t> ids(P.id.begin(), P.id.end());
    EXPECT_EQ(ids.size(), P.size());
    for (std::size_t i = 0; i < before.size(); ++i) {
        if (!flag[i]) {
            EXPECT_EQ(P.id[i], before.id[i]);
            EXPECT_EQ(P.mass[i], before.mass[i]);
            continue;
        }
        EXPECT_GE(P.id[i], 3 * 2000);
        EXPECT_EQ(P.level[i], before.level[i] + 1);
        EXPECT_DOUBLE_EQ(P.h[i], plan.alpha * before.h[i]);
        EXPECT_EQ(P.rho[i], before.rho[i]);
    }
    for (std::size_t i = before.size(); i < P.size(); ++i) EXPECT_GE(P.id[i], 3 * 2000);
}

// The density error of one split particle, computed from the daughters splitParticles made
// (positions, masses, h), by the midpoint rule on a grid over the mother's support:
// E* = int (rho_m - rho_d)^2 / int rho_m^2. It must match the tabulated E* (SplittingWeights,
// computed by a different quadrature of the overlap integrals): the two quadratures agree to
// ~1e-6 relative (docs/variable-resolution.md); 2e-3 relative allows for this grid's coarser
// spacing (h/40 in 2-D, h/16 in 3-D) on an integrand whose E* is itself a small difference.
template <int D>
void checkDensityError(StencilType type) {
    const Real h = 0.013, m = 0.17;
    ParticleSet<D> P;
    Vec<D> x0;
    for (int k = 0; k < D; ++k) x0[k] = 0.1 * (k + 1);
    P.push_back(x0, Vec<D>::zero(), 1000, m, h, ParticleType::fluid, 0);
    const SplittingPlan plan = makeSplittingPlan(type);
    std::int64_t nextId = 1;
    splitParticles(P, std::vector<std::uint8_t>{1}, plan, nextId);
    const WendlandC2<D> Km(h), Kd(plan.alpha * h);
    const int cells = D == 2 ? 40 : 16;
    const Real dx = h / cells;
    const int nAxis = 2 * 2 * cells + 2;   // covers the mother's support 2h (daughters' is inside it)
    Real err = 0, ref = 0;
    const long total = D == 2 ? long(nAxis) * nAxis : long(nAxis) * nAxis * nAxis;
    for (long q = 0; q < total; ++q) {
        const long idx[3] = {q % nAxis, (q / nAxis) % nAxis, q / (long(nAxis) * nAxis)};
        Vec<D> x;
        for (int k = 0; k < D; ++k) x[k] = x0[k] + (idx[k] - nAxis / 2 + 0.5) * dx;
        const Real rm = m * Km.W(norm(x - x0));
        Real rd = 0;
        for (std::size_t i = 0; i < P.size(); ++i) rd += P.mass[i] * Kd.W(norm(x - P.x[i]));
        err += (rm - rd) * (rm - rd);
        ref += rm * rm;
    }
    const Real Estar = err / ref;
    EXPECT_NEAR(Estar, plan.Estar, 2e-3 * plan.Estar) << plan.stencil.name;
    EXPECT_GT(plan.Estar, 0);
}

} // namespace

TEST(ParticleSplitting, ConservesMassMomentumAngularMomentumSquare) { checkConservation<2>(StencilType::Square); }
TEST(ParticleSplitting, ConservesMassMomentumAngularMomentumHexagonal) { checkConservation<2>(StencilType::Hexagonal); }
TEST(ParticleSplitting, ConservesMassMomentumAngularMomentumCube) { checkConservation<3>(StencilType::Cube); }
TEST(ParticleSplitting, ConservesMassMomentumAngularMomentumIcosahedron) {
    checkConservation<3>(StencilType::Icosahedron);
}

TEST(ParticleSplitting, DaughtersDensityErrorIsTabulatedEstar2D) {
    checkDensityError<2>(StencilType::Square);
    checkDensityError<2>(StencilType::Hexagonal);
}
TEST(ParticleSplitting, DaughtersDensityErrorIsTabulatedEstar3D) {
    checkDensityError<3>(StencilType::Cube);
    checkDensityError<3>(StencilType::Icosahedron);
}

TEST(ParticleSplitting, RefusesAStencilOfTheOtherDimension) {
    ParticleSet<2> P = randomFluid<2>(3, 1);
    std::int64_t next = 100;
    EXPECT_THROW(splitParticles(P, std::vector<std::uint8_t>(3, 1), makeSplittingPlan(StencilType::Cube), next),
                 std::invalid_argument);
}
