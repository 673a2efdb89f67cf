// The pair loop: conservation laws that hold to round-off for any particle arrangement, and
// what each density-diffusion policy does to a hydrostatic column.
#include "neighbours/CellGrid.h"
#include "physics/ForceModel.h"
#include "physics/TaitEquationOfState.h"

#include <gtest/gtest.h>

#include <random>

using namespace sph;

namespace {

template <int D>
struct Fixture {
    ParticleSet<D> P;
    PhysicsParameters<D> prm;
    CellGrid<D> grid;
    std::vector<Real> p, c;

    // Jittered lattice of n^D fluid particles, spacing dp, random velocities and densities.
    Fixture(int n, double dp, double jitter, double dv, double drho, unsigned seed, bool gravity) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(-1, 1);
        prm.rho0 = 1000;
        prm.gamma = 7;
        prm.c0 = 20;
        prm.B = prm.c0 * prm.c0 * prm.rho0 / prm.gamma;
        prm.h = 1.3 * dp;
        prm.eta2 = 0.01 * prm.h * prm.h;
        prm.alpha = 0.05;
        prm.nu = 1e-3;
        prm.delta = 0.1;
        for (int k = 0; k < D; ++k) prm.gravity[k] = 0;
        if (gravity) prm.gravity[D - 1] = -9.81;
        const int total = D == 2 ? n * n : n * n * n;
        for (int q = 0; q < total; ++q) {
            int idx[3] = {q % n, (q / n) % n, q / (n * n)};
            Vec<D> x, v;
            for (int k = 0; k < D; ++k) {
                x[k] = (idx[k] + 0.5) * dp + jitter * dp * u(rng);
                v[k] = dv * u(rng);
            }
            const Real rho = prm.rho0 * (1 + drho * u(rng));
            P.push_back(x, v, rho, prm.rho0 * std::pow(dp, D), prm.h, ParticleType::fluid, q);
        }
        Vec<D> lo, hi;
        for (int k = 0; k < D; ++k) {
            lo[k] = -dp;
            hi[k] = (n + 1) * dp;
        }
        grid.setup(lo, hi, 3 * prm.h);  // covers every kernel's support (quintic: 3h)
        std::vector<std::uint32_t> perm;
        grid.sort(P.x, perm);
        ParticleSet<D> S = P;
        for (std::size_t i = 0; i < perm.size(); ++i) {
            S.x[i] = P.x[perm[i]];
            S.v[i] = P.v[perm[i]];
            S.rho[i] = P.rho[perm[i]];
            S.id[i] = P.id[perm[i]];
        }
        P = S;
        updateEos();
    }

    void updateEos() {
        TaitEquationOfState eos{prm.rho0, prm.gamma, prm.B, prm.c0};
        p.resize(P.size());
        c.resize(P.size());
        for (std::size_t i = 0; i < P.size(); ++i) {
            p[i] = eos.pressure(P.rho[i]);
            c[i] = eos.soundSpeed(P.rho[i]);
        }
    }

    ForceResult<D> evaluate(const Schemes& s, const ViscositySettings& v) {
        auto model = makeForceModel<D>(s, v, prm);
        ForceResult<D> out;
        model->evaluate(ForceInput<D>{P, p, c, grid, prm}, out);
        return out;
    }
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
