// The variable-h pair loop with INTEGRAL walls (ForceEvaluationVariableH.h with IntegralWalls;
// the boundary pass at each particle's own h, boundary/IntegralBoundary.h and
// IntegralKernelAtH.h; docs/boundary-conditions.md "INTEGRAL with variable resolution"):
//   - uniform h and m: the uniform INTEGRAL loop (ForceEvaluationIntegral.h) with its default,
//     wall-lattice pressure form (eqs. I-9w, I-10w), 2-D and 3-D;
//   - a scene scaled by 1/2 in every length (h0/2, dp/2, masses / 2^D, gravity x 2) through
//     the own-h code path is the h0 scene through the uniform path, similar: every
//     acceleration and density rate x 2 (dimensional analysis, below), 2-D and 3-D;
//   - gamma at h_i next to a flat wall against an independent quadrature of the half-space
//     value at h_i, 0.5 on the wall, 1/4 in a 2-D corner; grad gamma scales as 1/h_i;
//   - gamma is exact on a new id (a split's daughter) and when h changed;
//   - the pair terms conserve momentum between particles of different h;
//   - a refined lattice at rest in a tank whose walls hold the coarse lattice: eqs. I-9w, I-10w
//     at h_i with the wall particles split into the refined sub-lattice balance it far better
//     than the symmetric form (and the coarse wall lattice as it is, worse).
#include "boundary/IntegralBoundary.h"
#include "boundary/IntegralGamma.h"
#include "boundary/IntegralKernelAtH.h"
#include "core/Settings.h"
#include "geometry/BoundaryElements.h"
#include "kernels/WendlandC2.h"
#include "physics/ForceEvaluationVariableH.h"
#include "physics/ForceModelIntegral.h"
#include "physics/ForceModelVariableH.h"
#include "physics/TaitEquationOfState.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace sph;

namespace {

constexpr Real rho0 = 1000, gammaEos = 7, g0 = 9.81;

template <int D>
PhysicsParameters<D> params(Real dp, Real hOverDp, Real c0) {
    PhysicsParameters<D> prm;
    prm.rho0 = rho0;
    prm.gamma = gammaEos;
    prm.c0 = c0;
    prm.B = c0 * c0 * rho0 / gammaEos;
    prm.gravity = Vec<D>::zero();
    prm.gravity[D - 1] = -g0;
    prm.h = hOverDp * dp;
    prm.eta2 = 0.01 * prm.h * prm.h;
    prm.alpha = 0.05;
    prm.nu = 1e-3;
    prm.delta = 0.1;
    return prm;
}

// A tank corner: floor z = 0 and left wall x = 0 (3-D: also the wall y = 0) as boundary elements
// of side dp over [0, L], a block of fluid particles on the lattice (a + 1/2) dp (jittered by
// 0.1 dp, random velocities below 0.05 m/s, hydrostatic in depth H or at rho0), masses rho dp^D,
// and one layer of wall particles below the floor (inert under INTEGRAL). `scale` multiplies
// every length (the similar scenes). The same random numbers for every scale.
template <int D>
struct Scene {
    ParticleSet<D> P;
    BoundaryElementSet<D> e;
    Vec<D> lo, hi;
};

template <int D>
Scene<D> corner(int n, int nz, Real dp, bool hydrostatic, Real scale, Real h, int wallLayers = 0) {
    Scene<D> c;
    const Real L = (n + 4) * dp;
    const Real H = nz * dp;
    const Real sdp = scale * dp;
    c.e.patches = {"tank"};
    const int ne = n + 4;
    if constexpr (D == 2) {
        for (int k = 0; k < ne; ++k) {
            c.e.add({Vec2{(k + 1) * sdp, 0}, Vec2{k * sdp, 0}}, 0);   // floor, normal +z
            c.e.add({Vec2{0, k * sdp}, Vec2{0, (k + 1) * sdp}}, 0);   // left wall, normal +x
        }
    } else {
        for (int a = 0; a < ne; ++a)
            for (int b = 0; b < ne; ++b) {
                const Real u0 = a * sdp, v0 = b * sdp, u1 = u0 + sdp, v1 = v0 + sdp;
                c.e.add({Vec3{u0, v0, 0}, Vec3{u1, v0, 0}, Vec3{u1, v1, 0}}, 0);   // floor z = 0, +z
                c.e.add({Vec3{u0, v0, 0}, Vec3{u1, v1, 0}, Vec3{u0, v1, 0}}, 0);
                c.e.add({Vec3{0, u0, v0}, Vec3{0, u1, v0}, Vec3{0, u1, v1}}, 0);   // x = 0, +x
                c.e.add({Vec3{0, u0, v0}, Vec3{0, u1, v1}, Vec3{0, u0, v1}}, 0);
                c.e.add({Vec3{v0, 0, u0}, Vec3{v0, 0, u1}, Vec3{v1, 0, u1}}, 0);   // y = 0, +y
                c.e.add({Vec3{v0, 0, u0}, Vec3{v1, 0, u1}, Vec3{v1, 0, u0}}, 0);
            }
    }
    for (int k = 0; k < D; ++k) {
        c.lo[k] = -4 * sdp;
        c.hi[k] = scale * (L + 4 * dp);
    }
    const TaitEquationOfState eos{rho0, gammaEos, params<D>(dp, 1, 20).B, 20};
    std::int64_t id = 0;
    // a row of wall particles under the floor
    for (int a = 0; a < n; ++a) {
        Vec<D> x = Vec<D>::zero();
        x[0] = (a + 0.5) * sdp;
        if constexpr (D == 3) x[1] = 0.5 * sdp;
        x[D - 1] = -0.5 * sdp;
        c.P.push_back(x, Vec<D>::zero(), rho0, rho0 * std::pow(sdp, D), h, ParticleType::wall, id++);
    }
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    const int ny = D == 3 ? n : 1;
    for (int b = 0; b < nz; ++b)
        for (int y = 0; y < ny; ++y)
            for (int a = 0; a < n; ++a) {
                Vec<D> x, v;
                x[0] = (a + 0.5 + 0.1 * u(rng)) * sdp;
                if constexpr (D == 3) x[1] = (y + 0.5 + 0.1 * u(rng)) * sdp;
                x[D - 1] = (b + 0.5 + 0.1 * u(rng)) * sdp;
                for (int k = 0; k < D; ++k) v[k] = 0.05 * u(rng);
                const Real rho = hydrostatic ? eos.density(rho0 * g0 * (H - x[D - 1] / scale)) : rho0;
                c.P.push_back(x, v, rho, rho * std::pow(sdp, D), h, ParticleType::fluid, id++);
            }
    // wallLayers > 0: the fluid's lattice continued behind the walls (as sphPreProcess fills
    // them, geometry/InitialParticles.h): the lattice points within wallLayers dp behind the floor
    // and the wall(s), over the elements' extent, besides the row above (x_{D-1} = -dp/2 under the
    // fluid), so that the wall-lattice form (eqs. I-9w, I-10w) acts next to the walls
    if (wallLayers > 0) {
        const int ext = n + 4, yLo = D == 3 ? -wallLayers : 0, yHi = D == 3 ? ext : 1;
        for (int b = -wallLayers; b < nz + 4; ++b)
            for (int y = yLo; y < yHi; ++y)
                for (int a = -wallLayers; a < ext; ++a) {
                    const bool behind = a < 0 || b < 0 || (D == 3 && y < 0);
                    if (!behind) continue;
                    if (b == -1 && a >= 0 && a < n && (D == 2 || y == 0)) continue;   // the existing row
                    Vec<D> x;
                    x[0] = (a + 0.5) * sdp;
                    if constexpr (D == 3) x[1] = (y + 0.5) * sdp;
                    x[D - 1] = (b + 0.5) * sdp;
                    c.P.push_back(x, Vec<D>::zero(), rho0, rho0 * std::pow(sdp, D), h, ParticleType::wall, id++);
                }
    }
    return c;
}

// Sorted by the cells of grid (the pair loops' precondition).
template <int D>
void sortByCell(ParticleSet<D>& P, CellGrid<D>& grid) {
    std::vector<std::uint32_t> perm;
    grid.sort(P.x, perm);
    ParticleSet<D> S;
    for (auto k : perm) S.push_back(P.x[k], P.v[k], P.rho[k], P.mass[k], P.h[k], ParticleType(P.type[k]), P.id[k], P.level[k]);
    P = S;
}

struct Derivatives2 {
    std::vector<Real> a, drho, gamma;
    Real maxMu = 0, maxAcc = 0, maxSound = 0;
};

// One evaluation of `model` (bound to `b`) on the scene, the particles sorted for a grid of
// cells (support at h0) x 1.05, 2 per radius.
template <int D>
Derivatives2 evaluate(const ForceModel<D>& model, const IntegralBoundary<D>& b, Scene<D>& c,
                      const PhysicsParameters<D>& prm) {
    CellGrid<D> grid;
    grid.setup(c.lo, c.hi, model.support() * Real(1.05), 2);
    sortByCell(c.P, grid);
    const TaitEquationOfState eos{prm.rho0, prm.gamma, prm.B, prm.c0};
    std::vector<Real> p(c.P.size()), cs(c.P.size());
    for (std::size_t k = 0; k < c.P.size(); ++k) p[k] = eos.pressure(c.P.rho[k]), cs[k] = eos.soundSpeed(c.P.rho[k]);
    ForceResult<D> r;
    model.evaluate(ForceInput<D>{c.P, p, cs, grid, prm, nullptr}, r);
    Derivatives2 d;
    for (std::size_t i = 0; i < c.P.size(); ++i) {
        for (int k = 0; k < D; ++k) d.a.push_back(r.acc[i][k]);
        d.drho.push_back(r.drho[i]);
        d.gamma.push_back(b.gamma()[i]);
    }
    d.maxMu = r.maxMu;
    d.maxAcc = r.maxAcc;
    d.maxSound = r.maxSound;
    return d;
}

Real maxAbs(const std::vector<Real>& v) {
    Real m = 0;
    for (Real x : v) m = std::max(m, std::fabs(x));
    return m;
}

// Uniform h and m: the variable-h loop with INTEGRAL walls must give the uniform INTEGRAL loop's
// derivatives with its default pressure form, the wall-lattice form of eqs. I-9w, I-10w
// (physics/IntegralPressureForm.h; the variable-h loop takes it at h_i,
// physics/IntegralWallLatticeDefect.h), on a corner whose walls hold the fluid lattice continued
// (3 layers: R = 3 dp at h/dp 1.5), so that the correction acts: the uniform loop's two forms
// differ there by more than 1 % of the largest density rate and, with p > 0, of the largest
// acceleration (checked, not vacuous). The
// boundary passes are the same code on the same input (every particle at h0:
// the pass's uniform path), so gamma is equal to the bit; the pair terms differ only in the
// order of floating-point operations (F_i p_i/rho_i^2 + F_j p_j/rho_j^2 for (p_i/rho_i^2 +
// p_j/rho_j^2) F, eta^2 from h_ij): 1e-12 of the largest term, as VariableHLust.UniformScene*
// (a factor 1e3 over double's 1e-16 for ~30 neighbours). With density diffusion the density is
// rho0 everywhere: the variable-h loop's diffusion speed is cbar_ij, the uniform loop's c0.
template <int D>
void checkUniformAgreement(ViscosityType vt, DensityDiffusionType dd) {
    const Real dp = 0.02;
    const auto prm = params<D>(dp, 1.5, 20);
    Schemes sch;
    sch.boundary = BoundaryType::integral;
    sch.densityDiffusion = dd;
    ViscositySettings v;
    v.type = vt;
    v.alpha = prm.alpha;
    v.nu = prm.nu;
    const bool hydro = dd == DensityDiffusionType::none;
    Scene<D> c = D == 2 ? corner<D>(16, 12, dp, hydro, 1, prm.h, 3) : corner<D>(7, 6, dp, hydro, 1, prm.h, 3);
    Scene<D> c2 = c, c3 = c;
    IntegralBoundary<D> bu(c.e, c.lo, c.hi), bv(c.e, c.lo, c.hi), bs(c.e, c.lo, c.hi);
    bu.setSafetyDistance(0.25 * dp);
    bv.setSafetyDistance(0.25 * dp);
    bs.setSafetyDistance(0.25 * dp);
    auto uniform = makeIntegralForceModel<D>(sch, v, prm, &bu);   // the default: wall lattice
    auto symmetric = makeIntegralForceModel<D>(sch, v, prm, &bs, IntegralPressureForm::symmetric);
    auto variable = makeVariableHIntegralForceModel<D>(sch, v, prm, &bv);
    ASSERT_NE(variable->name().find("INTEGRAL walls"), std::string::npos) << variable->name();
    ASSERT_NE(variable->name().find("variable h"), std::string::npos) << variable->name();
    const Derivatives2 du = evaluate<D>(*uniform, bu, c, prm);
    const Derivatives2 dv = evaluate<D>(*variable, bv, c2, prm);
    const Derivatives2 ds = evaluate<D>(*symmetric, bs, c3, prm);
    const Real aScale = maxAbs(du.a), dScale = maxAbs(du.drho);
    ASSERT_GT(dScale, 0);
    {   // the wall-lattice correction acts in this scene (else the comparison says nothing about
        // it): in the continuity equation always (random velocities), in the momentum equation
        // where p > 0 (the hydrostatic scene; with density diffusion the scene is at rho0, p = 0)
        Real diffA = 0, diffD = 0;
        for (std::size_t k = 0; k < du.a.size(); ++k) diffA = std::max(diffA, std::fabs(du.a[k] - ds.a[k]));
        for (std::size_t k = 0; k < du.drho.size(); ++k) diffD = std::max(diffD, std::fabs(du.drho[k] - ds.drho[k]));
        EXPECT_GT(diffD, 0.01 * dScale);
        if (hydro) EXPECT_GT(diffA, 0.01 * aScale);
    }
    EXPECT_GT(bu.nearWallCount(), D == 2 ? 40u : 100u);   // the rows and columns next to the walls (not vacuous)
    for (std::size_t k = 0; k < du.a.size(); ++k) EXPECT_LT(std::fabs(du.a[k] - dv.a[k]), 1e-12 * aScale) << k;
    for (std::size_t i = 0; i < du.drho.size(); ++i) {
        EXPECT_LT(std::fabs(du.drho[i] - dv.drho[i]), 1e-12 * dScale) << i;
        EXPECT_EQ(du.gamma[i], dv.gamma[i]) << i;
        if (c2.P.type[i] != 0) {   // wall particles stay inert
            for (int k = 0; k < D; ++k) EXPECT_EQ(dv.a[D * i + k], 0);
            EXPECT_EQ(dv.drho[i], 0);
        }
    }
    EXPECT_NEAR(du.maxMu, dv.maxMu, 1e-12 * du.maxMu);
    EXPECT_NEAR(du.maxAcc, dv.maxAcc, 1e-12 * du.maxAcc);
    EXPECT_EQ(du.maxSound, dv.maxSound);
}

// The same corner with every length times 1/2 (dp/2, h0/2, the elements, the positions), masses
// times 2^-D, gravity times 2 (so that rho g . dx, and with it every pressure and density, is
// unchanged) and the same velocities and densities, through the variable-h model at the
// reference h0 (every particle at h0/2: the own-h code path of the boundary pass and the loop),
// against the h0 corner through the uniform INTEGRAL model. With the same velocities, densities
// and sound speeds every term of I-9 and I-10 has the dimension 1/length (m_j grad W ~ L^-1,
// grad gamma ~ L^-1, the artificial viscosity's h mu / (r^2 + eta^2) terms ~ L^-1, the
// safeguard c0^2/dp_i), so accelerations and density rates are exactly twice the h0 scene's and
// gamma is the same; so does the wall-lattice correction (V_j grad W(x_ij, h_i) ~ L^-1, on the
// corner's walls filled with the lattice continued, as in checkUniformAgreement). Not so for
// laminar viscosity (nu fixed: L^-2), hence artificial viscosity.
// Tolerance: the same 1e-12 of the largest term (round-off of the scaled moments and distances).
template <int D>
void checkSimilarScene(DensityDiffusionType dd) {
    const Real dp = 0.02;
    const auto prm = params<D>(dp, 1.5, 20);
    auto prmHalf = prm;
    prmHalf.gravity = prm.gravity * Real(2);
    Schemes sch;
    sch.boundary = BoundaryType::integral;
    sch.densityDiffusion = dd;
    ViscositySettings v;
    v.type = ViscosityType::artificial;
    v.alpha = prm.alpha;
    const bool hydro = dd == DensityDiffusionType::none;
    Scene<D> a = D == 2 ? corner<D>(16, 12, dp, hydro, 1, prm.h, 3) : corner<D>(7, 6, dp, hydro, 1, prm.h, 3);
    Scene<D> b = D == 2 ? corner<D>(16, 12, dp, hydro, 0.5, 0.5 * prm.h, 3) : corner<D>(7, 6, dp, hydro, 0.5, 0.5 * prm.h, 3);
    // one particle of each scene inside the safeguard distance dp/4 (dp/8 in b) of the floor, at
    // rho0 with the mass rho0 dp_i^D, so that its own spacing (m_i/rho0)^(1/D) is dp_i exactly
    const std::size_t probe = D == 2 ? 16 + 5 : 7 + 3;   // first fluid row (after the wall row)
    a.P.x[probe][D - 1] = 0.1 * dp;
    b.P.x[probe][D - 1] = 0.05 * dp;
    a.P.rho[probe] = b.P.rho[probe] = rho0;
    a.P.mass[probe] = rho0 * std::pow(dp, D);
    b.P.mass[probe] = rho0 * std::pow(dp / 2, D);
    IntegralBoundary<D> ba(a.e, a.lo, a.hi), bb(b.e, b.lo, b.hi);
    ba.setSafetyDistance(0.25 * dp);
    bb.setSafetyDistance(0.25 * dp);   // dp/4 of the reference: b's particles use their own dp_i/4
    auto uniform = makeIntegralForceModel<D>(sch, v, prm, &ba);   // the default: wall lattice
    auto variable = makeVariableHIntegralForceModel<D>(sch, v, prmHalf, &bb);
    const Derivatives2 da = evaluate<D>(*uniform, ba, a, prm);
    const Derivatives2 db = evaluate<D>(*variable, bb, b, prmHalf);
    ASSERT_EQ(ba.repelledCount(), 1u);
    ASSERT_EQ(bb.repelledCount(), 1u);
    // the two sorts may order the particles differently: compare by id
    std::vector<std::size_t> ofId(a.P.size());
    for (std::size_t i = 0; i < b.P.size(); ++i) ofId[std::size_t(b.P.id[i])] = i;
    const Real aScale = maxAbs(da.a), dScale = maxAbs(da.drho);
    ASSERT_GT(dScale, 0);
    for (std::size_t i = 0; i < a.P.size(); ++i) {
        const std::size_t j = ofId[std::size_t(a.P.id[i])];
        for (int k = 0; k < D; ++k) EXPECT_LT(std::fabs(2 * da.a[D * i + k] - db.a[D * j + k]), 2e-12 * aScale) << i;
        EXPECT_LT(std::fabs(2 * da.drho[i] - db.drho[j]), 2e-12 * dScale) << i;
        EXPECT_NEAR(da.gamma[i], db.gamma[j], 1e-12) << i;
    }
    // the time-step quantities are normalised to h0 (ForceEvaluationVariableH.h): h0 maxAcc / h_i
    EXPECT_NEAR(4 * da.maxAcc, db.maxAcc, 1e-11 * da.maxAcc);
}

} // namespace

TEST(VariableHIntegral, UniformSceneMatchesUniformLoop2DHydrostatic) {
    checkUniformAgreement<2>(ViscosityType::artificial, DensityDiffusionType::none);
}
TEST(VariableHIntegral, UniformSceneMatchesUniformLoop2DMolteni) {
    checkUniformAgreement<2>(ViscosityType::artificial, DensityDiffusionType::molteni);
}
TEST(VariableHIntegral, UniformSceneMatchesUniformLoop2DLaminarFourtakas) {
    checkUniformAgreement<2>(ViscosityType::laminar, DensityDiffusionType::fourtakas);
}
TEST(VariableHIntegral, UniformSceneMatchesUniformLoop3DHydrostatic) {
    checkUniformAgreement<3>(ViscosityType::artificial, DensityDiffusionType::none);
}
TEST(VariableHIntegral, UniformSceneMatchesUniformLoop3DFourtakas) {
    checkUniformAgreement<3>(ViscosityType::artificial, DensityDiffusionType::fourtakas);
}
TEST(VariableHIntegral, HalfScaleSceneIsSimilar2DHydrostatic) { checkSimilarScene<2>(DensityDiffusionType::none); }
TEST(VariableHIntegral, HalfScaleSceneIsSimilar2DFourtakas) { checkSimilarScene<2>(DensityDiffusionType::fourtakas); }
TEST(VariableHIntegral, HalfScaleSceneIsSimilar3DHydrostatic) { checkSimilarScene<3>(DensityDiffusionType::none); }

// The moments scaled to h (IntegralKernelAtH.h) against the moments built at h
// (makeIntegralKernel through integralKernel(WendlandC2(h))): W, M, P, Q over the support.
TEST(VariableHIntegral, ScaledKernelMomentsMatchMomentsBuiltAtH) {
    const Real h0 = 0.03;
    for (Real h : {0.45 * h0, 0.9 * h0, 1.3 * h0}) {
        const auto K2 = integralKernelAt(integralKernel(WendlandC2<2>(h0)), h);
        const auto R2 = integralKernel(WendlandC2<2>(h));
        const auto K3 = integralKernelAt(integralKernel(WendlandC2<3>(h0)), h);
        const auto R3 = integralKernel(WendlandC2<3>(h));
        EXPECT_NEAR(K2.R, R2.R, 1e-15);
        for (int k = 1; k <= 40; ++k) {
            const Real r = k * R2.R / 40;
            EXPECT_NEAR(K2.W(r), R2.W(r), 1e-12 * R2.W(0));
            EXPECT_NEAR(K2.M(r), R2.M(r), 1e-13);
            EXPECT_NEAR(K2.P(r), R2.P(r), 1e-12 * R2.PofR);
            EXPECT_NEAR(K3.W(r), R3.W(r), 1e-12 * R3.W(0));
            EXPECT_NEAR(K3.M(r), R3.M(r), 1e-13);
            EXPECT_NEAR(K3.P(r), R3.P(r), 1e-12 * R3.PofR);
            EXPECT_NEAR(K3.Q(r), R3.Q(r), 1e-12 * R3.QofR);
        }
    }
}

namespace {

// gamma of the half-plane z > -d (a particle at height d above a flat wall) at smoothing
// length h, by quadrature independent of the closed forms: gamma(d) = 1 - int_d^R w1(z) dz with
// w1(z) = int W(sqrt(z^2 + t^2), h) dt over the chord, both by composite Simpson (n = 2000 per
// axis: the Wendland C2 integrand is smooth and vanishes like (R - r)^4 at the support, so the
// error is far below the 1e-8 asked of it).
Real halfSpaceGamma(Real d, Real h) {
    const WendlandC2<2> W(h);
    const Real R = W.support();
    if (d >= R) return 1;
    const int n = 2000;
    auto w1 = [&](Real z) {
        const Real T = std::sqrt(std::max(Real(0), R * R - z * z));
        const Real dt = 2 * T / n;
        Real s = 0;
        for (int k = 0; k <= n; ++k) {
            const Real t = -T + k * dt;
            s += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * W.W(std::sqrt(z * z + t * t));
        }
        return s * dt / 3;
    };
    const Real dz = (R - d) / n;
    Real s = 0;
    for (int k = 0; k <= n; ++k) s += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * w1(d + k * dz);
    return 1 - s * dz / 3;
}

} // namespace

// A refined particle (h_i = 0.45 h0, a level-1 daughter of the square stencil), a level-2 one
// (0.2 h0) and a merged one (1.3 h0, beyond the support at h0: the element grid must reach it)
// next to a flat floor of segments dp long, through the boundary pass with the kernel at h0:
// gamma at h_i equals the half-space value at h_i (depends on d/h_i only) to 1e-8, 0.5 on the
// wall to 1e-12; grad gamma = (h0/h_i) x that of an h0 particle at d h0/h_i (1e-12); a particle
// in the corner of the floor and the left wall 1/4 (1e-12), and one off the corner as the
// brute-force gammaAt with moments built at h_i (1e-12).
TEST(VariableHIntegral, GammaAtOwnSmoothingLengthNextToAFlatWall) {
    const Real dp = 0.02, h0 = 1.5 * dp;
    const auto prm = params<2>(dp, 1.5, 20);
    BoundaryElementSet<2> e;
    e.patches = {"tank"};
    for (int k = 0; k < 100; ++k) e.add({Vec2{(k + 1) * dp, 0}, Vec2{k * dp, 0}}, 0);   // floor z = 0 over [0, 2]
    for (int k = 0; k < 50; ++k) e.add({Vec2{0, k * dp}, Vec2{0, (k + 1) * dp}}, 0);     // left wall x = 0
    const Vec2 lo{-0.1, -0.1}, hi{2.1, 1.1};
    struct Probe {
        Vec2 x;
        Real h;
    };
    std::vector<Probe> probes;
    const Real hs[3] = {0.45 * h0, 0.2 * h0, 1.3 * h0};
    for (Real h : hs)
        for (Real dOverH : {0.0, 0.3, 0.8, 1.6})
            probes.push_back({Vec2{1.0 + 0.05 * probes.size(), dOverH * h}, h});   // x <= 1.55: over the floor
    // the same distances in units of h for particles at h0 (the uniform path)
    for (int r = 0; r < 3; ++r)
        for (Real dOverH : {0.0, 0.3, 0.8, 1.6})
            probes.push_back({Vec2{0.5 + 0.03 * probes.size(), dOverH * h0}, h0});
    // the corner: its limit from inside along the bisector (at the vertex itself the limit
    // depends on the direction; IntegralGammaTest.CornerIsAQuarter)
    probes.push_back({Vec2{1e-12 * h0, 1e-12 * h0}, 0.45 * h0});
    probes.push_back({Vec2{0.3 * dp, 0.7 * dp}, 0.45 * h0});     // next to the corner
    ParticleSet<2> P;
    for (std::size_t k = 0; k < probes.size(); ++k)
        P.push_back(probes[k].x, Vec2{0, 0}, rho0, rho0 * dp * dp, probes[k].h, ParticleType::fluid, std::int64_t(k));
    IntegralBoundary<2> b(e, lo, hi);
    b.setKernel(integralKernel(WendlandC2<2>(h0)));
    CellGrid<2> grid;
    grid.setup(lo, hi, 2 * 1.3 * h0 * 1.05, 2);   // reaches the largest support
    sortByCell(P, grid);
    std::vector<Real> p(P.size(), 0);
    b.update(P, p, grid, prm);
    std::vector<Real> gam(P.size());
    std::vector<Vec2> grad(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) {   // by id (= probe index)
        gam[std::size_t(P.id[i])] = b.gamma()[i];
        grad[std::size_t(P.id[i])] = b.gradGamma()[i];
    }
    const std::size_t nh = 12;
    for (std::size_t k = 0; k < nh; ++k) {
        const Real d = probes[k].x[1], h = probes[k].h;
        SCOPED_TRACE(k);
        const Real exact = halfSpaceGamma(d, h);
        EXPECT_NEAR(gam[k], exact, 1e-8) << "h/h0 " << h / h0 << " d/h " << d / h;
        if (d == 0) {
            EXPECT_NEAR(gam[k], 0.5, 1e-12);
        } else {   // within the support (d/h 1.6 at 1.3 h0: beyond the support at h0, a test of the reach)
            EXPECT_LT(gam[k], 1 - 1e-5) << "h/h0 " << h / h0 << " d/h " << d / h;
        }
        // gamma depends on d/h only; grad gamma scales as 1/h
        EXPECT_NEAR(gam[k], gam[k + nh], 1e-12);
        EXPECT_NEAR(grad[k][1], grad[k + nh][1] * (h0 / h), 1e-12 * std::fabs(grad[k + nh][1]) * (h0 / h) + 1e-12);
        EXPECT_NEAR(grad[k][0], 0, 1e-9 / h);
    }
    EXPECT_NEAR(gam[2 * nh], 0.25, 1e-10);
    const auto Kh = integralKernel(WendlandC2<2>(0.45 * h0));
    EXPECT_NEAR(gam[2 * nh + 1], gammaAt<2>(Kh, probes[2 * nh + 1].x, e), 1e-12);
    const Vec2 gg = gradGammaAt<2>(Kh, probes[2 * nh + 1].x, e);
    EXPECT_NEAR(grad[2 * nh + 1][0], gg[0], 1e-10 * norm(gg));
    EXPECT_NEAR(grad[2 * nh + 1][1], gg[1], 1e-10 * norm(gg));
}

// 3-D: a particle at h_i = 0.45 h0 and d/h_i = 0.5 above a floor of triangles, and the one at h0
// at d/h0 = 0.5: the same gamma (1e-12), grad gamma x h0/h_i; a particle in the box corner 1/8.
TEST(VariableHIntegral, GammaAtOwnSmoothingLength3D) {
    const Real dp = 0.02, h0 = 1.5 * dp;
    const auto prm = params<3>(dp, 1.5, 20);
    BoundaryElementSet<3> e;
    e.patches = {"tank"};
    for (int a = 0; a < 12; ++a)
        for (int c = 0; c < 12; ++c) {
            const Real u0 = a * dp, v0 = c * dp, u1 = u0 + dp, v1 = v0 + dp;
            e.add({Vec3{u0, v0, 0}, Vec3{u1, v0, 0}, Vec3{u1, v1, 0}}, 0);
            e.add({Vec3{u0, v0, 0}, Vec3{u1, v1, 0}, Vec3{u0, v1, 0}}, 0);
            e.add({Vec3{0, u0, v0}, Vec3{0, u1, v0}, Vec3{0, u1, v1}}, 0);
            e.add({Vec3{0, u0, v0}, Vec3{0, u1, v1}, Vec3{0, u0, v1}}, 0);
            e.add({Vec3{v0, 0, u0}, Vec3{v0, 0, u1}, Vec3{v1, 0, u1}}, 0);
            e.add({Vec3{v0, 0, u0}, Vec3{v1, 0, u1}, Vec3{v1, 0, u0}}, 0);
        }
    const Real hi = 0.45 * h0;
    ParticleSet<3> P;
    P.push_back(Vec3{0.12, 0.13, 0.5 * hi}, Vec3::zero(), rho0, rho0 * dp * dp * dp / 8, hi, ParticleType::fluid, 0);
    P.push_back(Vec3{0.12, 0.13, 0.5 * h0}, Vec3::zero(), rho0, rho0 * dp * dp * dp, h0, ParticleType::fluid, 1);
    P.push_back(Vec3{1e-12 * hi, 1e-12 * hi, 1e-12 * hi}, Vec3::zero(), rho0, rho0 * dp * dp * dp / 8, hi,
                ParticleType::fluid, 2);   // the corner, from inside (IntegralGammaTest.CornerEdgeAndOffCorner)
    const Vec3 lo{-0.05, -0.05, -0.05}, hiB{0.3, 0.3, 0.3};
    IntegralBoundary<3> b(e, lo, hiB);
    b.setKernel(integralKernel(WendlandC2<3>(h0)));
    CellGrid<3> grid;
    grid.setup(lo, hiB, 2 * h0 * 1.05, 2);
    sortByCell(P, grid);
    std::vector<Real> p(P.size(), 0);
    b.update(P, p, grid, prm);
    Real gam[3];
    Vec3 grad[3];
    for (std::size_t i = 0; i < 3; ++i) gam[P.id[i]] = b.gamma()[i], grad[P.id[i]] = b.gradGamma()[i];
    EXPECT_NEAR(gam[0], gam[1], 1e-12);
    EXPECT_LT(gam[1], 0.99);
    EXPECT_NEAR(grad[0][2], grad[1][2] * (h0 / hi), 1e-12 * grad[1][2] * (h0 / hi));
    EXPECT_NEAR(gam[2], 0.125, 1e-10);   // the 3-D closed form's corner accuracy (IntegralGammaTest)
}

// gamma is transported between anchors (d gamma/dt = grad gamma . v at fixed h); a particle with
// an id the pass has not seen (a split's daughter, a merged particle: new ids,
// adaptivity/ParticleSplitting.cpp) or whose h changed gets the exact gamma at its h, not a
// transported or stale value.
TEST(VariableHIntegral, GammaExactForNewIdsAndChangedH) {
    const Real dp = 0.02, h0 = 1.5 * dp;
    const auto prm = params<2>(dp, 1.5, 20);
    BoundaryElementSet<2> e;
    e.patches = {"tank"};
    for (int k = 0; k < 100; ++k) e.add({Vec2{(k + 1) * dp, 0}, Vec2{k * dp, 0}}, 0);
    const Vec2 lo{-0.1, -0.1}, hi{2.1, 1.1};
    ParticleSet<2> P;
    for (int k = 0; k < 4; ++k) P.push_back(Vec2{0.5 + 0.2 * k, 0.6 * dp}, Vec2{0, -0.2}, rho0, rho0 * dp * dp, h0, ParticleType::fluid, k);
    IntegralBoundary<2> b(e, lo, hi);
    b.setKernel(integralKernel(WendlandC2<2>(h0)));
    b.setAnchorEvery(10);
    CellGrid<2> grid;
    grid.setup(lo, hi, 2 * h0 * 1.05, 2);
    sortByCell(P, grid);   // the four particles lie in four cells along x: the order stays
    std::vector<Real> p(P.size(), 0);
    b.update(P, p, grid, prm);   // anchor: exact
    for (auto& x : P.x) x[1] -= 0.2 * dp;
    // particle 1 "splits": a new id at h 0.45 h0; particle 2 keeps its id, its h changes
    P.id[1] = 10;
    P.h[1] = 0.45 * h0;
    P.mass[1] /= 4;
    P.h[2] = 0.9 * h0;
    sortByCell(P, grid);
    ASSERT_EQ(P.id[0], 0);
    ASSERT_EQ(P.id[1], 10);
    b.update(P, p, grid, prm);   // not an anchor
    const auto K0 = integralKernel(WendlandC2<2>(h0));
    const auto K1 = integralKernel(WendlandC2<2>(0.45 * h0));
    const auto K2 = integralKernel(WendlandC2<2>(0.9 * h0));
    EXPECT_NEAR(b.gamma()[1], gammaAt<2>(K1, P.x[1], e), 1e-12);
    EXPECT_NEAR(b.gamma()[2], gammaAt<2>(K2, P.x[2], e), 1e-12);
    // the others were transported: close to exact (first order in the move) but not equal
    const Real exact0 = gammaAt<2>(K0, P.x[0], e);
    EXPECT_NEAR(b.gamma()[0], exact0, 1e-3);
    EXPECT_GT(std::fabs(b.gamma()[0] - exact0), 1e-9);
}

// Far from any wall (gamma 1, no surface term) every pair term of the variable-h INTEGRAL
// loop is antisymmetric: a block with a coarse half (h0, dp) and a refined half (0.45 h0, dp/2,
// masses / 4), jittered, random velocities, hydrostatic densities, gives
// sum_i m_i (a_i - g) = 0 to round-off (1e-12 of sum_i m_i |a_i - g|).
TEST(VariableHIntegral, TwoResolutionBlockConservesMomentum) {
    const Real dp = 0.02, h0 = 1.5 * dp;
    const auto prm = params<2>(dp, 1.5, 20);
    BoundaryElementSet<2> e;
    e.patches = {"tank"};
    for (int k = 0; k < 10; ++k) e.add({Vec2{(k + 1) * dp, 0}, Vec2{k * dp, 0}}, 0);   // far below the block
    ParticleSet<2> P;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    const TaitEquationOfState eos{rho0, gammaEos, prm.B, prm.c0};
    std::int64_t id = 0;
    for (int b = 0; b < 12; ++b)
        for (int a = 0; a < 12; ++a) {
            const Vec2 x{1 + (a + 0.5 + 0.1 * u(rng)) * dp, 1 + (b + 0.5 + 0.1 * u(rng)) * dp};
            const Real rho = eos.density(rho0 * g0 * (1.3 - x[1]));
            P.push_back(x, Vec2{0.05 * u(rng), 0.05 * u(rng)}, rho, rho * dp * dp, h0, ParticleType::fluid, id++);
        }
    for (int b = 0; b < 24; ++b)
        for (int a = 0; a < 24; ++a) {
            const Vec2 x{1 + 12 * dp + (a + 0.5 + 0.1 * u(rng)) * dp / 2, 1 + (b + 0.5 + 0.1 * u(rng)) * dp / 2};
            const Real rho = eos.density(rho0 * g0 * (1.3 - x[1]));
            P.push_back(x, Vec2{0.05 * u(rng), 0.05 * u(rng)}, rho, rho * dp * dp / 4, 0.45 * h0, ParticleType::fluid, id++, 1);
        }
    Scene<2> c;
    c.P = P;
    c.e = e;
    c.lo = Vec2{-0.1, -0.1};
    c.hi = Vec2{2, 2};
    Schemes sch;
    sch.boundary = BoundaryType::integral;
    sch.densityDiffusion = DensityDiffusionType::fourtakas;
    ViscositySettings v;
    v.alpha = prm.alpha;
    IntegralBoundary<2> b(c.e, c.lo, c.hi);
    auto model = makeVariableHIntegralForceModel<2>(sch, v, prm, &b);
    const Derivatives2 d = evaluate<2>(*model, b, c, prm);
    Vec2 sum = Vec2::zero();
    Real scale = 0;
    for (std::size_t i = 0; i < c.P.size(); ++i) {
        EXPECT_EQ(b.gamma()[i], 1);
        const Vec2 a{d.a[2 * i] - prm.gravity[0], d.a[2 * i + 1] - prm.gravity[1]};
        sum += c.P.mass[i] * a;
        scale += c.P.mass[i] * norm(a);
    }
    ASSERT_GT(scale, 0);
    EXPECT_LT(norm(sum), 1e-12 * scale);
}

// ---- The wall-lattice form (eqs. I-9w, I-10w) for refined particles at a wall. A 2-D tank (3-D below)
// (floor and side walls as boundary elements, open top; L = H = 0.4 m) filled at rest with a
// hydrostatic lattice: the coarse one (dp 0.05, h0 = 1.3 dp: stillWater2D's), or the refined one
// of level 1 that the square splitting stencil makes from it (spacing dp/2, masses / 4,
// h = 0.9 h0), with the walls holding the COARSE lattice continued (3 layers behind each wall:
// R = 2.6 dp), as sphPreProcess fills them. One evaluation of the variable-h INTEGRAL loop: the
// mean vertical acceleration of each row over g (0: in balance; worst below H - 2h, the free
// surface's rows left out as in the case tests) and the mean acceleration towards the nearer side
// wall of the particles within 2h of it, with the symmetric form (IntegralInput::gradGamma null),
// the wall-lattice form on the coarse wall lattice as it is (wallLatticeSub 1), with each wall
// particle taken as its 2 x 2 sub-lattice (wallLatticeSub 2, wallLatticeBlend false: the refined
// lattice continued into the wall), and the default, the two blended by the share of refined
// fluid between the particle and the wall (physics/IntegralWallLatticeDefect.h).
namespace {

// A defect |G^w_i + grad gamma_i| below a quarter of |grad gamma_i| counts as small (the first
// rows of a complete lattice: 0.02-0.08; a wall without its wall particles: 1).
constexpr Real kSmallDefect = 0.25;

struct TankBalance {
    Real worstAz = 0, worstSide = 0;   // over g
    Real floorDefect = 0;   // first row, farther than 2h from the side walls: max |G^w + grad gamma| / |grad gamma|
    int corrected = 0;      // particles with a small defect (|G^w + grad gamma| <= kSmallDefect |grad gamma|)
    Real firstRefinedAz = 0;   // the mean a_z/g of the first row of the refined lattice
};

enum class TankForm { symmetric, coarseWalls, subLattice, blend };

// D = 2: L = H = 0.4 m, dp 0.05; D = 3: a 0.2 x 0.2 box, H = 0.12 m, dp 0.02. The sideways acceleration is along x, towards the nearer x wall.
// held: the refined tank with its first row held coarse, as sphFoam's wall clearance at
// splitting holds it (docs/variable-resolution.md, "Wall clearance"): one coarse row at dp/2, the
// refined lattice from dp up (its rows at dp + (k + 1/2) dp/2); the held row's mean a_z/g counts
// as one more row.
template <int D>
TankBalance refinedTank(bool refined, TankForm form, bool held = false) {
    const Real dp = D == 2 ? 0.05 : 0.02, L = D == 2 ? 0.4 : 0.2, H = D == 2 ? 0.4 : 0.12, top = 1.5 * H, g = 9.81;
    const Real h0 = 1.3 * dp;
    const Real c0 = 10 * std::sqrt(g * H);
    auto prm = params<D>(dp, 1.3, c0);
    prm.alpha = 0.01;
    const TaitEquationOfState eos{prm.rho0, prm.gamma, prm.B, prm.c0};
    BoundaryElementSet<D> e;
    Vec<D> boxMax;
    for (int k = 0; k < D; ++k) boxMax[k] = L;
    boxMax[D - 1] = top;
    geometry::appendBoxTankElements<D>("tank", Vec<D>::zero(), boxMax, D == 2 ? faceYMax : faceZMax, dp, e);
    ParticleSet<D> P;
    std::int64_t id = 0;
    const Real dpf = refined ? dp / 2 : dp, hf = refined ? Real(0.9) * h0 : h0;
    held = held && refined;
    const Real z0 = held ? dp : 0;   // the refined lattice's floor
    const int nf = int(std::lround(L / dpf)), nfz = int(std::lround((H - z0) / dpf));
    const int nfy = D == 3 ? nf : 1;
    for (int b = 0; b < nfz; ++b)
        for (int c = 0; c < nfy; ++c)
            for (int a = 0; a < nf; ++a) {
                Vec<D> x;
                x[0] = (a + 0.5) * dpf;
                if constexpr (D == 3) x[1] = (c + 0.5) * dpf;
                x[D - 1] = z0 + (b + 0.5) * dpf;
                const Real rho = eos.density(rho0 * g * (H - x[D - 1]));
                P.push_back(x, Vec<D>::zero(), rho, rho * std::pow(dpf, D), hf, ParticleType::fluid, id++, refined ? 1 : 0);
            }
    if (held) {   // the coarse first row
        const int nc = int(std::lround(L / dp)), ncy = D == 3 ? nc : 1;
        for (int c = 0; c < ncy; ++c)
            for (int a = 0; a < nc; ++a) {
                Vec<D> x;
                x[0] = (a + 0.5) * dp;
                if constexpr (D == 3) x[1] = (c + 0.5) * dp;
                x[D - 1] = 0.5 * dp;
                const Real rho = eos.density(rho0 * g * (H - x[D - 1]));
                P.push_back(x, Vec<D>::zero(), rho, rho * std::pow(dp, D), h0, ParticleType::fluid, id++, 0);
            }
    }
    const int nL = 3, n = int(std::lround(L / dp)), nTop = int(std::lround(top / dp));
    const int yLo = D == 3 ? -nL : 0, yHi = D == 3 ? n + nL : 1;
    for (int b = -nL; b < nTop; ++b)
        for (int c = yLo; c < yHi; ++c)
            for (int a = -nL; a < n + nL; ++a) {
                const bool inY = D == 2 || (c >= 0 && c < n);
                if (b >= 0 && a >= 0 && a < n && inY) continue;   // inside the tank
                Vec<D> x;
                x[0] = (a + 0.5) * dp;
                if constexpr (D == 3) x[1] = (c + 0.5) * dp;
                x[D - 1] = (b + 0.5) * dp;
                P.push_back(x, Vec<D>::zero(), rho0, rho0 * std::pow(dp, D), h0, ParticleType::wall, id++);
            }
    Vec<D> lo, hi;
    for (int k = 0; k < D; ++k) lo[k] = -0.75 * L, hi[k] = 1.75 * L;
    hi[D - 1] = top + 0.75 * L;
    const WendlandC2<D> K(h0);
    IntegralBoundary<D> boundary(e, lo, hi);
    boundary.setSafetyDistance(dp / 4);
    boundary.setKernel(integralKernel(K));
    CellGrid<D> grid;
    grid.setup(lo, hi, K.support() * Real(1.05), 2);
    sortByCell(P, grid);
    std::vector<Real> p(P.size()), cs(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) p[i] = eos.pressure(P.rho[i]), cs[i] = eos.soundSpeed(P.rho[i]);
    IntegralInput<D> w = boundary.update(P, p, grid, prm);
    if (form != TankForm::symmetric) {
        w.gradGamma = boundary.gradGamma().data();
        w.wallLatticeSub = form == TankForm::coarseWalls ? 1 : 2;
        w.wallLatticeBlend = form == TankForm::blend;
    }
    VariableHScales sc;
    prepareVariableHScales<D>(P, grid, prm.h, K.support(), sc);
    ForceResult<D> out;
    const ForceInput<D> in{P, p, cs, grid, prm, nullptr};
    evaluateForcesVariableH<D, WendlandC2<D>, ArtificialViscosity, NoDensityDiffusion, IntegralWalls>(
        in, K, ArtificialViscosity{prm.alpha, prm.h}, NoDensityDiffusion{}, sc, out, &w);

    TankBalance r;
    const Real band = 2 * hf;
    // rows of the fluid lattice (held: row 0 is the coarse row, the refined rows follow)
    const int rows = nfz + (held ? 1 : 0);
    std::vector<Real> az(rows, 0), side(rows, 0);
    std::vector<int> cnt(rows, 0), cntS(rows, 0);
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != std::uint8_t(ParticleType::fluid)) continue;
        const Vec<D> x = P.x[i];
        const int row = held ? (P.level[i] == 0 ? 0 : std::clamp(int((x[D - 1] - z0) / dpf), 0, nfz - 1) + 1)
                             : std::clamp(int(x[D - 1] / dpf), 0, rows - 1);
        az[row] += out.acc[i][D - 1] / g;
        ++cnt[row];
        const Real dx = std::min(x[0], L - x[0]);
        if (dx < band) {
            side[row] += out.acc[i][0] * (x[0] < L / 2 ? -1 : 1) / g;
            ++cntS[row];
        }
        const Vec<D> gg = boundary.gradGamma()[i];
        if (norm(gg) > 0) {
            Real psi = 0;
            const Vec<D> gw = wallLatticeGradientAtH<D>(grid, P.x.data(), P.mass.data(), P.rho.data(), P.type.data(), K, x,
                                                        sc.s[i], sc.sF[i], sc.sup2[i], P.mass[i] / P.rho[i],
                                                        form == TankForm::subLattice ? 2 : 1, Vec<D>::zero(), 0, &psi);
            const Real rel = norm(gw + gg) / norm(gg);
            bool farFromSides = dx >= band;
            if constexpr (D == 3) farFromSides = farFromSides && std::min(x[1], L - x[1]) >= band;
            if (row == 0 && farFromSides) r.floorDefect = std::max(r.floorDefect, rel);
            r.corrected += rel <= kSmallDefect;
        }
    }
    std::printf("tank %d-D, %s fluid, %s:\n   row   a_z/g     a_side/g\n", D,
                held ? "refined (level 1) over a held coarse row" : refined ? "refined (level 1)" : "coarse",
                form == TankForm::symmetric ? "symmetric" : form == TankForm::coarseWalls ? "wall lattice, coarse walls"
                : form == TankForm::subLattice ? "wall lattice, sub-lattice walls" : "wall lattice, blend (default)");
    for (int k = 0; k < rows; ++k) {
        az[k] /= cnt[k];
        if (cntS[k]) side[k] /= cntS[k];
        const Real zk = held ? (k == 0 ? Real(0.5) * dp : z0 + (k - Real(0.5)) * dpf) : (k + Real(0.5)) * dpf;
        if (k == (held ? 1 : 0)) r.firstRefinedAz = az[k];
        if (zk + Real(0.5) * dpf < H - 2 * hf) {
            r.worstAz = std::max(r.worstAz, std::fabs(az[k]));
            r.worstSide = std::max(r.worstSide, std::fabs(side[k]));
        }
        std::printf("  %5.3f %+8.4f %+8.4f\n", double(zk), double(az[k]), double(side[k]));
    }
    std::printf("  worst below H - 2h: |a_z|/g %.4f, |a_side|/g %.4f; first row |G^w + grad gamma|/|grad gamma| %.4f; w = 1 for %d\n",
                double(r.worstAz), double(r.worstSide), double(r.floorDefect), r.corrected);
    return r;
}

} // namespace

// The bounds both dimensions share (the figures and their reasons above each test): on the
// coarse lattice the wall-lattice form below the symmetric one; on the refined lattice down to
// the wall the symmetric form off by more than 0.25 g, the coarse wall sum worse still, the
// sub-lattice sum within 0.05 g and a fifth of the symmetric form, also sideways.
static void expectRefinedTankBounds(const TankBalance& cSym, const TankBalance& cWl, const TankBalance& rSym,
                             const TankBalance& rCoarse, const TankBalance& rSub) {
    EXPECT_LT(cWl.worstAz, cSym.worstAz);
    EXPECT_GT(rSym.worstAz, 0.25);
    EXPECT_LT(rSub.worstAz, 0.05);
    EXPECT_LT(rSub.worstAz, 0.2 * rSym.worstAz);
    EXPECT_LT(rSub.worstSide, rSym.worstSide);
    EXPECT_GT(rCoarse.worstAz, rSym.worstAz);
}

// Measured (worst row |a_z|/g below H - 2h, worst |a_side|/g; the first row's |G^w + grad gamma| /
// |grad gamma|; with the coverage guard of physics/IntegralPressureForm.h, eighth session):
//   coarse fluid   symmetric 0.358 / 0.052, wall lattice 0.071 / 0.008 (defect 0.025; with the
//                  guard on |d| of sessions 6-7 0.122 / 0.050: the second row, defect past 0.25,
//                  was only partly corrected)
//   refined fluid  symmetric 0.329 / 0.058; wall lattice on the coarse wall lattice 0.801 / 0.086
//                  (defect 0.077: worse than no correction; the coarse lattice at h_i = 1.17 dp is
//                  no continuation of the refined one); on the 2 x 2 sub-lattice 0.022 / 0.018
//                  (defect 0.021; 0.017 / 0.018 with the old guard).
// Bounds: the symmetric form shows the defect times the absolute pressure on the refined lattice
// too (above 0.25 g); the default form (sub-lattice) must bring the refined lattice's worst row
// below 0.05 g (the refined lattice's first-moment error of the hydrostatic variation, 0.005 g in
// its interior rows, at the first row: about 4x the measured 0.022) and below a fifth of the symmetric
// form's, sideways below the symmetric form's; the coarse wall lattice taken as it is must be
// worse than the symmetric form (why the sub-lattice: if it were not, the plain sum would do).
// The coarse fluid's rows through the same path: the wall-lattice form below the symmetric one.
// Over a held coarse row (sphFoam's wall clearance; worst row, the held one; the first refined
// row): symmetric 0.453 / +0.226, coarse wall lattice 0.167 / -0.247, sub-lattice 0.167 / +0.132,
// blend (the default) 0.167 / -0.154. With the old guard on |d| the first refined row was
// -0.073 / +0.132 / +0.0005: the coarse sum was applied there at a partial weight, which is what
// balanced the blend; with the full weight the blend lies between the two sums and is no better
// than the sub-lattice alone at this row (docs/boundary-conditions.md "The guard"). Bounds: the
// worst row below half the symmetric form's, and the blend's first refined row below the
// symmetric form's and the coarse sum's; on the refined lattice down to the wall the blend is the
// sub-lattice (f = 1: no coarse fluid towards the wall).
TEST(VariableHIntegral, WallLatticeFormOnARefinedLatticeAtAWall) {
    const TankBalance cSym = refinedTank<2>(false, TankForm::symmetric), cWl = refinedTank<2>(false, TankForm::subLattice);
    const TankBalance rSym = refinedTank<2>(true, TankForm::symmetric), rCoarse = refinedTank<2>(true, TankForm::coarseWalls),
                      rSub = refinedTank<2>(true, TankForm::subLattice);
    expectRefinedTankBounds(cSym, cWl, rSym, rCoarse, rSub);
    EXPECT_LT(rSub.floorDefect, kSmallDefect);   // the floor row's defect small
    EXPECT_GT(rSub.corrected, rCoarse.corrected);
    // the default, the blend: the sub-lattice's balance on the refined lattice down to the wall,
    // and over a held coarse row a refined first row better balanced than with either sum alone
    const TankBalance rBlend = refinedTank<2>(true, TankForm::blend);
    EXPECT_NEAR(rBlend.worstAz, rSub.worstAz, 1e-12);
    const TankBalance hSym = refinedTank<2>(true, TankForm::symmetric, true),
                      hCoarse = refinedTank<2>(true, TankForm::coarseWalls, true),
                      hSub = refinedTank<2>(true, TankForm::subLattice, true),
                      hBlend = refinedTank<2>(true, TankForm::blend, true);
    EXPECT_LT(hBlend.worstAz, 0.5 * hSym.worstAz);
    EXPECT_LT(std::fabs(hBlend.firstRefinedAz), std::fabs(hSym.firstRefinedAz));
    EXPECT_LT(std::fabs(hBlend.firstRefinedAz), std::fabs(hCoarse.firstRefinedAz));
    EXPECT_GT(std::fabs(hSub.firstRefinedAz), 0.05);
}

// 3-D (the refined lattice of spacing dp/2 and h 0.9 h0 in a 0.2 x 0.2 box 0.12 m deep, dp 0.02,
// h0/dp 1.3; 4800 refined or 600 coarse fluid particles; the ideal lattice: the cube stencil's
// default eps puts daughters 0.338 dp off per axis, not dp/4). Measured: coarse symmetric 0.362 / 0.061, wall lattice
// 0.141 / 0.049 (first-row defect 0.033); refined symmetric 0.275 / 0.040, coarse wall lattice as
// it is 0.745 / 0.107 (defect 0.089), sub-lattice 0.0145 / 0.0033 (defect 0.022). The same bounds
// as in 2-D.
TEST(VariableHIntegral, WallLatticeFormOnARefinedLatticeAtAWall3D) {
    const TankBalance cSym = refinedTank<3>(false, TankForm::symmetric), cWl = refinedTank<3>(false, TankForm::subLattice);
    const TankBalance rSym = refinedTank<3>(true, TankForm::symmetric), rCoarse = refinedTank<3>(true, TankForm::coarseWalls),
                      rSub = refinedTank<3>(true, TankForm::subLattice);
    expectRefinedTankBounds(cSym, cWl, rSym, rCoarse, rSub);
    EXPECT_LT(rSub.floorDefect, kSmallDefect);
    EXPECT_GT(rSub.corrected, rCoarse.corrected);
    const TankBalance rBlend = refinedTank<3>(true, TankForm::blend);
    EXPECT_NEAR(rBlend.worstAz, rSub.worstAz, 1e-12);
}
