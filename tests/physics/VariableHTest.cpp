// The variable-h pair loop (ForceEvaluationVariableH.h, Vacondio et al. 2013): it reduces to
// the uniform loop on a uniform scene, it matches a direct O(N^2) evaluation of its equations
// on a two-resolution scene, and its pair terms conserve momentum and volume there.
#include "physics/ForceModelVariableH.h"
#include "support/LatticeScene.h"

#include "kernels/CubicSpline.h"
#include "kernels/QuinticSpline.h"
#include "kernels/WendlandC2.h"

#include <gtest/gtest.h>

#include <random>

using namespace sph;

namespace {

Schemes schemes(DensityDiffusionType d, KernelType k) {
    Schemes s;
    s.densityDiffusion = d;
    s.kernel = k;
    return s;
}

ViscositySettings viscosity(ViscosityType t, double alpha, double nu) {
    ViscositySettings v;
    v.type = t;
    v.alpha = alpha;
    v.nu = nu;
    return v;
}

template <int D>
ForceResult<D> evaluateVariable(const ParticleSet<D>& P, const std::vector<Real>& p, const std::vector<Real>& c,
                                const CellGrid<D>& grid, const PhysicsParameters<D>& prm, const Schemes& s,
                                const ViscositySettings& v) {
    auto model = makeVariableHForceModel<D>(s, v, prm);
    ForceResult<D> out;
    model->evaluate(ForceInput<D>{P, p, c, grid, prm}, out);
    return out;
}

template <int D>
Real maxNorm(const std::vector<Vec<D>>& a) {
    Real s = 0;
    for (const auto& x : a) s = std::max(s, norm(x));
    return s;
}

// Uniform h and m: the variable-h loop must give the uniform loop's derivatives. The two differ
// only in the order of floating-point operations ((p_i + p_j) F against p_i F + p_j F, the
// diffusion's h c factor applied per pair), so they agree to a few ulps of the largest term:
// 1e-12 relative to the largest acceleration (density rate) leaves a factor 1e3 over double's
// 1e-16 for the sum over ~30-100 neighbours.
// The density is rho0 everywhere so that c_i = c0 and cbar_ij = c0, the uniform loop's
// diffusion speed; gravity with Fourtakas' term gives a non-zero diffusion all the same.
template <int D>
void checkUniformAgreement(KernelType k, ViscosityType vt, DensityDiffusionType dt, double drho) {
    sph::testing::LatticeOptions o;
    o.n = D == 2 ? 20 : 8;
    o.jitter = 0.2;
    o.dv = 0.3;
    o.drho = drho;
    o.gravity = true;
    o.seed = 3;
    sph::testing::LatticeScene<D> f(o);
    const auto s = schemes(dt, k);
    const auto v = viscosity(vt, f.prm.alpha, f.prm.nu);
    const auto ru = f.evaluate(s, v);
    const auto rv = evaluateVariable<D>(f.P, f.p, f.c, f.grid, f.prm, s, v);
    const Real aScale = maxNorm(ru.acc);
    Real dScale = 0;
    for (Real d : ru.drho) dScale = std::max(dScale, std::fabs(d));
    ASSERT_GT(aScale, 0);
    ASSERT_GT(dScale, 0);
    for (std::size_t i = 0; i < f.P.size(); ++i) {
        EXPECT_LT(norm(ru.acc[i] - rv.acc[i]), 1e-12 * aScale) << "particle " << i;
        EXPECT_LT(std::fabs(ru.drho[i] - rv.drho[i]), 1e-12 * dScale) << "particle " << i;
    }
    EXPECT_NEAR(ru.maxAcc, rv.maxAcc, 1e-12 * ru.maxAcc);
    EXPECT_NEAR(ru.maxMu, rv.maxMu, 1e-12 * ru.maxMu + 1e-300);
    EXPECT_NEAR(ru.maxSound, rv.maxSound, 1e-12 * ru.maxSound);
}

// Two lattices side by side: coarse (dp, h0, m0) for x < L/2 and fine (dp/2, hf, m0/2^D) beyond,
// jittered, with random velocities and densities; one wall row under both so that the DBC
// continuity-only branch runs too.
template <int D>
struct TwoResolutionScene {
    ParticleSet<D> P;
    PhysicsParameters<D> prm;
    CellGrid<D> grid;
    std::vector<Real> p, c;

    TwoResolutionScene(double hFineOverH0, bool gravity, unsigned seed) {
        const double dp = 0.01;
        prm.rho0 = 1000;
        prm.gamma = 7;
        prm.c0 = 20;
        prm.B = prm.c0 * prm.c0 * prm.rho0 / prm.gamma;
        prm.h = 1.3 * dp;
        prm.eta2 = 0.01 * prm.h * prm.h;
        prm.alpha = 0.05;
        prm.nu = 1e-3;
        prm.delta = 0.1;
        prm.gravity = Vec<D>::zero();
        if (gravity) prm.gravity[D - 1] = -9.81;
        const int n = D == 2 ? 16 : 6;       // coarse particles per axis
        const double L = n * dp;
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(-1, 1);
        ParticleSet<D> raw;
        std::int64_t id = 0;
        auto add = [&](double spacing, double h, double m, bool fine) {
            const int nx = static_cast<int>(std::lround(L / 2 / spacing));
            const int ny = static_cast<int>(std::lround(L / spacing));
            const int nz = D == 3 ? ny : 1;
            for (int kz = 0; kz < nz; ++kz)
                for (int ky = 0; ky < ny; ++ky)
                    for (int kx = 0; kx < nx; ++kx) {
                        Vec<D> x, v;
                        x[0] = (fine ? L / 2 : 0) + (kx + 0.5) * spacing + 0.2 * spacing * u(rng);
                        x[1] = (ky + 0.5) * spacing + 0.2 * spacing * u(rng);
                        if constexpr (D == 3) x[2] = (kz + 0.5) * spacing + 0.2 * spacing * u(rng);
                        for (int k = 0; k < D; ++k) v[k] = 0.3 * u(rng);
                        raw.push_back(x, v, prm.rho0 * (1 + 0.02 * u(rng)), m, h, ParticleType::fluid, id++,
                                      fine ? 1 : 0);
                    }
        };
        const double m0 = prm.rho0 * std::pow(dp, D);
        add(dp, prm.h, m0, false);
        add(dp / 2, hFineOverH0 * prm.h, m0 / std::pow(2.0, D), true);
        // one wall row below y = 0 (x, z along the whole block)
        const int nw = static_cast<int>(std::lround(L / dp));
        for (int kz = 0; kz < (D == 3 ? nw : 1); ++kz)
            for (int kx = 0; kx < nw; ++kx) {
                Vec<D> x = Vec<D>::zero();
                x[0] = (kx + 0.5) * dp;
                x[1] = -0.5 * dp;
                if constexpr (D == 3) x[2] = (kz + 0.5) * dp;
                raw.push_back(x, Vec<D>::zero(), prm.rho0 * (1 + 0.01 * (u(rng) + 1)), m0, prm.h,
                              ParticleType::wall, id++);
            }
        Vec<D> lo, hi;
        for (int k = 0; k < D; ++k) {
            lo[k] = -2 * dp;
            hi[k] = L + 2 * dp;
        }
        grid.setup(lo, hi, 3 * prm.h, 1);   // covers every kernel's support at h0 >= h
        std::vector<std::uint32_t> perm;
        grid.sort(raw.x, perm);
        P.resize(raw.size());
        for (std::size_t i = 0; i < perm.size(); ++i) {
            const std::size_t o = perm[i];
            P.x[i] = raw.x[o];
            P.v[i] = raw.v[o];
            P.rho[i] = raw.rho[o];
            P.mass[i] = raw.mass[o];
            P.h[i] = raw.h[o];
            P.type[i] = raw.type[o];
            P.id[i] = raw.id[o];
            P.level[i] = raw.level[o];
        }
        const TaitEquationOfState eos{prm.rho0, prm.gamma, prm.B, prm.c0};
        p.resize(P.size());
        c.resize(P.size());
        for (std::size_t i = 0; i < P.size(); ++i) {
            p[i] = eos.pressure(P.rho[i]);
            c[i] = eos.soundSpeed(P.rho[i]);
        }
    }
};

// Direct evaluation of the equations of ForceEvaluationVariableH.h over all pairs, with a kernel
// object built at each particle's own h (no scaling trick, no cell grid): artificial viscosity
// and Molteni's diffusion.
template <int D, template <int> class Kernel>
void directEvaluation(const TwoResolutionScene<D>& s, std::vector<Vec<D>>& acc, std::vector<Real>& drho) {
    const auto& P = s.P;
    const std::size_t n = P.size();
    acc.assign(n, Vec<D>::zero());
    drho.assign(n, 0);
    const Real alpha = s.prm.alpha, delta = s.prm.delta;
    for (std::size_t i = 0; i < n; ++i) {
        const bool iFluid = P.type[i] == 0;
        const Kernel<D> Ki(P.h[i]);
        for (std::size_t j = 0; j < n; ++j) {
            if (j == i) continue;
            const bool jFluid = P.type[j] == 0;
            if (!iFluid && !jFluid) continue;
            const Kernel<D> Kj(P.h[j]);
            const Vec<D> xij = P.x[i] - P.x[j];
            const Vec<D> vij = P.v[i] - P.v[j];
            const Real r2 = norm2(xij), r = std::sqrt(r2);
            const Real Fi = Ki.F(r), Fj = Kj.F(r);
            if (Fi == 0 && Fj == 0) continue;
            drho[i] += P.mass[j] * dot(vij, xij) * Fj;
            if (!iFluid) continue;
            const Real hij = 0.5 * (P.h[i] + P.h[j]);
            const Real inv = 1 / (r2 + 0.01 * hij * hij);
            const Real Fbar = 0.5 * (Fi + Fj);
            const Real cbar = 0.5 * (s.c[i] + s.c[j]);
            acc[i] -= (P.mass[j] / (P.rho[i] * P.rho[j]) * (s.p[i] * Fj + s.p[j] * Fi)) * xij;
            const Real vx = dot(vij, xij);
            if (vx < 0) {
                const Real mu = hij * vx * inv;
                const Real Pi = -alpha * cbar * mu / (0.5 * (P.rho[i] + P.rho[j]));
                acc[i] -= (P.mass[j] * Pi * Fbar) * xij;
            }
            if (jFluid)
                drho[i] += 2 * delta * hij * cbar * (P.rho[j] - P.rho[i]) * (-Fbar * r2) * inv * P.mass[j] / P.rho[j];
        }
    }
}

template <int D, template <int> class Kernel>
void checkDirect(KernelType k) {
    const TwoResolutionScene<D> s(0.65, false, 11);
    const auto r = evaluateVariable<D>(s.P, s.p, s.c, s.grid, s.prm, schemes(DensityDiffusionType::molteni, k),
                                       viscosity(ViscosityType::artificial, s.prm.alpha, s.prm.nu));
    std::vector<Vec<D>> acc;
    std::vector<Real> drho;
    directEvaluation<D, Kernel>(s, acc, drho);
    const Real aScale = maxNorm(acc);
    Real dScale = 0;
    for (Real d : drho) dScale = std::max(dScale, std::fabs(d));
    // Same equations, different summation order and the kernel-scaling identity
    // F(r, h) = (h0/h)^(D+2) F(r h0/h, h0), exact up to round-off: 1e-11 relative.
    for (std::size_t i = 0; i < s.P.size(); ++i) {
        EXPECT_LT(norm(acc[i] - r.acc[i]), 1e-11 * aScale) << "particle " << i;
        EXPECT_LT(std::fabs(drho[i] - r.drho[i]), 1e-11 * dScale) << "particle " << i;
    }
}

// On the two-resolution scene without gravity or walls, sum_i m_i a_i = 0 (each pair force is
// antisymmetric: m_i m_j/(rho_i rho_j)(p_i F_j + p_j F_i) x_ij, viscosity with Fbar_ij, h_ij),
// and the diffusion term moves no volume: sum_i (m_i/rho_i) D_i = 0. The bound is round-off
// relative to the largest single contribution times the particle count.
template <int D>
void checkConservation(KernelType k, ViscosityType vt, DensityDiffusionType dt) {
    TwoResolutionScene<D> s(0.75, false, 5);
    // no walls: drop them (they are the last type in no particular order after the sort)
    ParticleSet<D> fluid;
    std::vector<Real> p, c;
    for (std::size_t i = 0; i < s.P.size(); ++i)
        if (s.P.type[i] == 0) {
            fluid.push_back(s.P.x[i], s.P.v[i], s.P.rho[i], s.P.mass[i], s.P.h[i], ParticleType::fluid, s.P.id[i],
                            s.P.level[i]);
            p.push_back(s.p[i]);
            c.push_back(s.c[i]);
        }
    // the removal keeps the cell order, so the grid's sort of the fluid subset is still valid
    std::vector<std::uint32_t> perm;
    s.grid.sort(fluid.x, perm);
    for (std::size_t i = 0; i < perm.size(); ++i) ASSERT_EQ(perm[i], i);
    const auto v = viscosity(vt, s.prm.alpha, s.prm.nu);
    const auto r = evaluateVariable<D>(fluid, p, c, s.grid, s.prm, schemes(dt, k), v);
    Vec<D> total = Vec<D>::zero();
    Real scale = 0;
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        total += fluid.mass[i] * r.acc[i];
        scale = std::max(scale, fluid.mass[i] * norm(r.acc[i]));
    }
    ASSERT_GT(scale, 0);
    for (int a = 0; a < D; ++a) EXPECT_LT(std::fabs(total[a]), 1e-12 * scale * fluid.size()) << "axis " << a;
    if (dt != DensityDiffusionType::none) {
        const auto r0 = evaluateVariable<D>(fluid, p, c, s.grid, s.prm, schemes(DensityDiffusionType::none, k), v);
        Real vol = 0, volScale = 0;
        for (std::size_t i = 0; i < fluid.size(); ++i) {
            const Real Vi = fluid.mass[i] / fluid.rho[i] * (r.drho[i] - r0.drho[i]);
            vol += Vi;
            volScale = std::max(volScale, std::fabs(Vi));
        }
        ASSERT_GT(volScale, 0);
        EXPECT_LT(std::fabs(vol), 1e-12 * volScale * fluid.size());
    }
}

} // namespace

TEST(VariableH, UniformSceneMatchesUniformLoop2D) {
    for (auto k : {KernelType::wendlandC2, KernelType::cubicSpline, KernelType::quinticSpline}) {
        checkUniformAgreement<2>(k, ViscosityType::artificial, DensityDiffusionType::fourtakas, 0);
        checkUniformAgreement<2>(k, ViscosityType::laminar, DensityDiffusionType::fourtakas, 0);
        checkUniformAgreement<2>(k, ViscosityType::artificial, DensityDiffusionType::none, 0.02);
    }
}

TEST(VariableH, UniformSceneMatchesUniformLoop3D) {
    for (auto k : {KernelType::wendlandC2, KernelType::quinticSpline}) {
        checkUniformAgreement<3>(k, ViscosityType::artificial, DensityDiffusionType::fourtakas, 0);
        checkUniformAgreement<3>(k, ViscosityType::laminar, DensityDiffusionType::none, 0.02);
    }
}

TEST(VariableH, TwoResolutionSceneMatchesDirectSum2D) {
    checkDirect<2, WendlandC2>(KernelType::wendlandC2);
    checkDirect<2, CubicSpline>(KernelType::cubicSpline);
}

TEST(VariableH, TwoResolutionSceneMatchesDirectSum3D) { checkDirect<3, WendlandC2>(KernelType::wendlandC2); }

TEST(VariableH, TwoResolutionSceneConservesMomentumAndVolume2D) {
    checkConservation<2>(KernelType::wendlandC2, ViscosityType::artificial, DensityDiffusionType::molteni);
    checkConservation<2>(KernelType::cubicSpline, ViscosityType::laminar, DensityDiffusionType::fourtakas);
}

TEST(VariableH, TwoResolutionSceneConservesMomentumAndVolume3D) {
    checkConservation<3>(KernelType::wendlandC2, ViscosityType::artificial, DensityDiffusionType::molteni);
    checkConservation<3>(KernelType::quinticSpline, ViscosityType::laminar, DensityDiffusionType::fourtakas);
}
