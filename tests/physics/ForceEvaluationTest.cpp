// The pair loop: conservation laws that hold to round-off for any particle arrangement, and
// what each density-diffusion policy does to a hydrostatic column.
#include "support/LatticeScene.h"

#include <gtest/gtest.h>

#include <random>

using namespace sph;

namespace {

// Jittered lattice of n^D fluid particles, spacing dp, random velocities and densities.
template <int D>
struct Fixture : sph::testing::LatticeScene<D> {
    Fixture(int n, double dp, double jitter, double dv, double drho, unsigned seed, bool gravity)
        : sph::testing::LatticeScene<D>(sph::testing::LatticeOptions{n, dp, jitter, dv, drho, seed, gravity}) {}
};

Schemes schemes(DensityDiffusionType d, KernelType k = KernelType::wendlandC2) {
    Schemes s;
    s.densityDiffusion = d;
    s.kernel = k;
    return s;
}

template <int D>
void checkMomentumAndMass(ViscosityType vt, DensityDiffusionType dt, KernelType kt) {
    Fixture<D> f(D == 2 ? 24 : 9, 0.01, 0.2, 0.5, 0.02, 7, false);
    ViscositySettings v;
    v.type = vt;
    v.alpha = f.prm.alpha;
    v.nu = f.prm.nu;
    const auto r = f.evaluate(schemes(dt, kt), v);
    // Total momentum change sum m_i a_i: every pair force is antisymmetric, so the sum is zero
    // up to round-off relative to the largest single contribution.
    Vec<D> total = Vec<D>::zero();
    Real scale = 0;
    Real volRate = 0, volScale = 0;
    for (std::size_t i = 0; i < f.P.size(); ++i) {
        total += f.P.mass[i] * r.acc[i];
        scale = std::max(scale, f.P.mass[i] * norm(r.acc[i]));
    }
    ASSERT_GT(scale, 0);
    for (int k = 0; k < D; ++k) EXPECT_LT(std::fabs(total[k]), 1e-11 * scale * f.P.size()) << "axis " << k;

    // Density diffusion alone moves no mass: sum_i V_i D_i = 0 (its pair term is antisymmetric).
    if (dt != DensityDiffusionType::none) {
        const auto r0 = f.evaluate(schemes(DensityDiffusionType::none, kt), v);
        for (std::size_t i = 0; i < f.P.size(); ++i) {
            const Real Di = r.drho[i] - r0.drho[i];
            volRate += f.P.mass[i] / f.P.rho[i] * Di;
            volScale = std::max(volScale, std::fabs(f.P.mass[i] / f.P.rho[i] * Di));
        }
        ASSERT_GT(volScale, 0);
        EXPECT_LT(std::fabs(volRate), 1e-11 * volScale * f.P.size());
    }
}

} // namespace

TEST(ForceEvaluation, ConservesMomentumArtificialViscosity2D) {
    checkMomentumAndMass<2>(ViscosityType::artificial, DensityDiffusionType::molteni, KernelType::wendlandC2);
}
TEST(ForceEvaluation, ConservesMomentumLaminar2D) {
    checkMomentumAndMass<2>(ViscosityType::laminar, DensityDiffusionType::fourtakas, KernelType::cubicSpline);
}
TEST(ForceEvaluation, ConservesMomentumArtificialViscosity3D) {
    checkMomentumAndMass<3>(ViscosityType::artificial, DensityDiffusionType::molteni, KernelType::quinticSpline);
}
TEST(ForceEvaluation, ConservesMomentumLaminar3D) {
    checkMomentumAndMass<3>(ViscosityType::laminar, DensityDiffusionType::fourtakas, KernelType::wendlandC2);
}

// A uniform lattice at rest with uniform density: no force and no density change on a
// particle whose support is full (symmetry), with any kernel.
TEST(ForceEvaluation, UniformLatticeAtRestIsInEquilibrium) {
    for (auto k : {KernelType::wendlandC2, KernelType::cubicSpline, KernelType::quinticSpline}) {
        Fixture<2> f(30, 0.01, 0.0, 0.0, 0.0, 1, false);
        for (auto& rho : f.P.rho) rho = 1010;  // p > 0 everywhere
        f.updateEos();
        const auto r = f.evaluate(schemes(DensityDiffusionType::molteni, k), ViscositySettings{});
        const double pScale = f.p[0] / f.prm.rho0 / 0.01;  // p / (rho dp): a one-sided pressure force
        for (std::size_t i = 0; i < f.P.size(); ++i) {
            bool interior = true;
            for (int a = 0; a < 2; ++a)
                interior = interior && f.P.x[i][a] > 0.08 && f.P.x[i][a] < 0.22;
            if (!interior) continue;
            EXPECT_LT(norm(r.acc[i]), 1e-10 * pScale);
            EXPECT_LT(std::fabs(r.drho[i]), 1e-9);
        }
    }
}

// Fourtakas et al. (2019): the diffusion acts on the dynamic density only, so a hydrostatic
// column gets no diffusive density change in its interior, while Molteni-Colagrossi's term
// does (the known drawback that motivated it).
TEST(ForceEvaluation, FourtakasDiffusionLeavesHydrostaticColumnAlone) {
    Fixture<2> f(40, 0.01, 0.0, 0.0, 0.0, 1, true);
    const double H = 0.4;
    TaitEquationOfState eos{f.prm.rho0, f.prm.gamma, f.prm.B, f.prm.c0};
    for (std::size_t i = 0; i < f.P.size(); ++i)
        f.P.rho[i] = eos.density(f.prm.rho0 * 9.81 * (H - f.P.x[i][1]));
    f.updateEos();
    const auto none = f.evaluate(schemes(DensityDiffusionType::none), ViscositySettings{});
    const auto fourtakas = f.evaluate(schemes(DensityDiffusionType::fourtakas), ViscositySettings{});
    const auto molteni = f.evaluate(schemes(DensityDiffusionType::molteni), ViscositySettings{});
    double maxF = 0, maxM = 0;
    for (std::size_t i = 0; i < f.P.size(); ++i) {
        if (f.P.x[i][0] < 0.1 || f.P.x[i][0] > 0.3 || f.P.x[i][1] < 0.1 || f.P.x[i][1] > 0.3) continue;
        maxF = std::max(maxF, std::fabs(fourtakas.drho[i] - none.drho[i]));
        maxM = std::max(maxM, std::fabs(molteni.drho[i] - none.drho[i]));
    }
    // Molteni's term sees the whole curvature of the hydrostatic density. Fourtakas' hydrostatic
    // density is linearised about p = 0, so at depth d it misses the curvature by a relative
    // 1 - (1 + rho0 g d / B)^(1/gamma - 2) ~ (2 - 1/gamma) rho0 g d / B: 9.6 % at the deepest
    // particle checked (d = 0.3 m). Allow that bound with a 25 % margin.
    const double dMax = H - 0.1;
    const double bound = 1.25 * (2 - 1 / f.prm.gamma) * f.prm.rho0 * 9.81 * dMax / f.prm.B;
    EXPECT_GT(maxM, 0);
    EXPECT_LT(maxF, bound * maxM);
}
