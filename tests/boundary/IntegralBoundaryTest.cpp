// The INTEGRAL wall condition in the pair loop (boundary/IntegralBoundary.h,
// physics/ForceEvaluationIntegral.h): a hydrostatic lattice at rest on a flat floor.
#include "boundary/IntegralBoundary.h"
#include "boundary/IntegralGamma.h"
#include "boundary/IntegralSegmentClosedForm.h"
#include "kernels/CubicSpline.h"
#include "kernels/QuinticSpline.h"
#include "kernels/WendlandC2.h"
#include "physics/ForceModelIntegral.h"
#include "physics/TaitEquationOfState.h"
#include "support/SortedScene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace sph;

namespace {

struct LatticeResult {
    Real worstRatio = 0;   // max over checked particles of |a_i| / tol_i
    Real maxAcc = 0;       // max |a_i| over checked particles [m/s^2]
    Real maxDelta0 = 0;    // max lattice gradient defect |sum_j V_j grad W_ij - grad gamma_i| [1/m]
    Real minGamma = 1;
    int checked = 0;
};

// Fluid lattice of spacing dp on a floor z = 0 (one segment per dp, x in [-1.2, 1.2]),
// x in [-1, 1], depth H, hydrostatic p = rho0 g (H - z) with rho from the equation of state,
// V_j = dp^2 exactly (m_j = rho_j dp^2), at rest. Checked: particles with |x| < 0.2 within the
// support of the floor (far from the lattice's open sides and top).
LatticeResult hydrostaticLattice(Real hOverDp, Real tolFactor) {
    const Real dp = 0.02, H = 0.5, g = 9.81, rho0 = 1000;
    PhysicsParameters<2> prm;
    prm.rho0 = rho0;
    prm.gamma = 7;
    prm.c0 = 10 * std::sqrt(g * H);
    prm.B = prm.c0 * prm.c0 * rho0 / prm.gamma;
    prm.gravity = Vec2{0, -g};
    prm.h = hOverDp * dp;
    prm.eta2 = 0.01 * prm.h * prm.h;
    prm.alpha = 0.01;
    const TaitEquationOfState eos{prm.rho0, prm.gamma, prm.B, prm.c0};

    BoundaryElementSet<2> e;
    e.patches = {"floor"};
    for (int k = 0; k < 120; ++k) {
        const Real x0 = -1.2 + k * dp;   // a -> b right to left: normal (0, 1), into the fluid
        e.add({Vec2{x0 + dp, 0}, Vec2{x0, 0}}, 0);
    }
    ParticleSet<2> P;
    const int nx = 100, nz = int(std::lround(H / dp));
    std::int64_t id = 0;
    for (int iz = 0; iz < nz; ++iz)
        for (int ix = 0; ix < nx; ++ix) {
            const Vec2 x{-1 + (ix + 0.5) * dp, (iz + 0.5) * dp};
            const Real rho = eos.density(rho0 * g * (H - x[1]));
            P.push_back(x, Vec2{0, 0}, rho, rho * dp * dp, prm.h, ParticleType::fluid, id++);
        }
    const Vec2 lo{-1.3, -0.1}, hi{1.3, H + 0.2};
    Schemes s;
    s.boundary = BoundaryType::integral;
    s.densityDiffusion = DensityDiffusionType::none;
    ViscositySettings vs;
    IntegralBoundary<2> boundary(e, lo, hi);
    const auto model = makeIntegralForceModel<2>(s, vs, prm, &boundary);
    CellGrid<2> grid;
    grid.setup(lo, hi, model->support() * Real(1.05), 2);
    const ParticleSet<2> Q = sph::testing::sortedByCell(grid, P, true);
    std::vector<Real> p, c;
    sph::testing::pressureAndSoundSpeed(Q, eos, p, c);
    ForceResult<2> out;
    model->evaluate(ForceInput<2>{Q, p, c, grid, prm, nullptr}, out);

    // Tolerance per particle, from the lattice's own quadrature error. Under a uniform
    // pressure the continuous operator (I-9) is exact, so the uniform part p_i of the pressure
    // leaves (1/gamma_i) (2 p_i / rho_i) delta0_i, delta0_i = |sum_j V_j grad W_ij - grad gamma_i|
    // (the lattice-vs-gamma defect, computed here from the lattice and the exact grad gamma);
    // the hydrostatic variation p_j - p_i ~ rho g |x_ij| over the support adds a lattice error
    // of the first moment, bounded by g times the largest lattice-vs-gamma discrepancy
    // measured at h/dp = 1.3 (3.1e-2, docs/formulation.md) with a safety factor 3: 0.1 g.
    const WendlandC2<2> W(prm.h);
    const IntegralKernel<2> K = integralKernel(W);
    LatticeResult r;
    for (std::size_t i = 0; i < Q.size(); ++i) {
        const Vec2 xi = Q.x[i];
        if (std::fabs(xi[0]) > 0.2 || xi[1] > K.R) continue;
        Vec2 lat = Vec2::zero();
        for (std::size_t j = 0; j < Q.size(); ++j) {
            const Vec2 xij = xi - Q.x[j];
            const Real rr = norm(xij);
            if (rr > 0 && rr < W.support()) lat += (dp * dp * W.F(rr)) * xij;
        }
        const Real gam = gammaAt<2>(K, xi, e);
        const Real delta0 = norm(lat - gradGammaAt<2>(K, xi, e));
        const Real tol = tolFactor * ((2 * p[i] / Q.rho[i]) * delta0 / gam + Real(0.1) * g);
        const Real a = norm(out.acc[i]);
        r.worstRatio = std::max(r.worstRatio, a / tol);
        r.maxAcc = std::max(r.maxAcc, a);
        r.maxDelta0 = std::max(r.maxDelta0, delta0);
        r.minGamma = std::min(r.minGamma, gam);
        ++r.checked;
        // the boundary pass's gamma is the exact one (anchorEvery 1)
        EXPECT_NEAR(boundary.gamma()[i], std::max(gam, IntegralBoundary<2>::gammaMin), 1e-12);
    }
    std::printf("h/dp %.1f: %d near-wall particles, max |a| = %.4g m/s^2 (%.3g g), max delta0 = %.3g 1/m, "
                "min gamma %.4f, worst |a|/tol %.3f\n",
                double(hOverDp), r.checked, double(r.maxAcc), double(r.maxAcc / g), double(r.maxDelta0),
                double(r.minGamma), double(r.worstRatio));
    return r;
}

} // namespace

// The pressure-gradient surface term balances gravity on a hydrostatic lattice next to a flat
// wall within the lattice's own quadrature error, and the balance improves with h/dp.
TEST(IntegralBoundary2D, HydrostaticLatticeAtRest) {
    const LatticeResult a = hydrostaticLattice(1.3, 1);
    const LatticeResult b = hydrostaticLattice(2, 1);
    const LatticeResult c = hydrostaticLattice(4, 1);
    for (const auto* r : {&a, &b, &c}) {
        EXPECT_GT(r->checked, 20);
        EXPECT_LT(r->worstRatio, 1);
        // the lowest row (z = dp/2) sees the floor: 1/2 < gamma < 1 (1/2 on the floor itself)
        EXPECT_GT(r->minGamma, 0.5);
        EXPECT_LT(r->minGamma, 0.99);
    }
    EXPECT_LT(c.maxAcc, a.maxAcc);
}

// gamma transported along a particle's path (anchorEvery > 1: Ferrand et al.'s d gamma/dt =
// grad gamma . v with the trapezoidal rule over each displacement) against the exact gamma.
// Path: from 0.95 R above a floor down to 0.3 dp, drifting sideways, in 60 steps. The
// trapezoidal rule's error per step is |dx|^3 |gamma'''| / 12 with |gamma'''| ~ 10 / h^3
// (Wendland C2; the 1-D marginal's third derivative), so over the path of length ~R in steps
// of R/60: 60 (R/60)^3 10 / (12 h^3) = 2.6e-3 (R = 2h); the bound asserted is 5e-3.
TEST(IntegralBoundary2D, TransportedGammaFollowsExact) {
    const Real dp = 0.02, h = 1.3 * dp;
    PhysicsParameters<2> prm;
    prm.rho0 = 1000;
    prm.gamma = 7;
    prm.c0 = 20;
    prm.B = prm.c0 * prm.c0 * prm.rho0 / prm.gamma;
    prm.h = h;
    BoundaryElementSet<2> e;
    e.patches = {"floor"};
    for (int k = 0; k < 40; ++k) e.add({Vec2{-0.4 + (k + 1) * dp, 0}, Vec2{-0.4 + k * dp, 0}}, 0);
    const WendlandC2<2> W(h);
    const IntegralKernel<2> K = integralKernel(W);
    const Vec2 lo{-0.5, -0.1}, hi{0.5, 0.5};
    IntegralBoundary<2> b(e, lo, hi);
    b.setKernel(K);
    b.setAnchorEvery(1000000);   // exact once, at the first update, then transported only
    CellGrid<2> grid;
    grid.setup(lo, hi, W.support() * Real(1.05), 2);
    ParticleSet<2> P;
    P.push_back(Vec2{0, 0.95 * K.R}, Vec2{0, 0}, prm.rho0, prm.rho0 * dp * dp, h, ParticleType::fluid, 0);
    std::vector<Real> p(1, 0);
    std::vector<std::uint32_t> perm;
    Real worst = 0;
    const int steps = 60;
    for (int k = 0; k <= steps; ++k) {
        const Real s = Real(k) / steps;
        P.x[0] = Vec2{0.3 * dp * s, (0.95 * K.R) * (1 - s) + 0.3 * dp * s};
        grid.sort(P.x, perm);
        b.update(P, p, grid, prm);
        worst = std::max(worst, std::fabs(b.gamma()[0] - gammaAt<2>(K, P.x[0], e)));
    }
    std::printf("transported gamma: worst |gamma - exact| = %.3g over %d steps\n", double(worst), steps);
    EXPECT_LT(worst, 5e-3);
    // it did reach the wall region (gamma 1 far away, 1/2 on the wall; 0.67 at 0.3 dp here)
    EXPECT_LT(b.gamma()[0], 0.75);
}

// The closed form of int_s W dS over a segment used by the solver's boundary pass equals the
// adaptive quadrature of the geometric core (1e-13) for every kernel, at distances from 0 to
// beyond the support and segments cut by the support and by the knots: to 1e-10 / h
// (round-off of the recurrence at q <= 3, terms up to q^11).
TEST(IntegralBoundary2D, ClosedFormSegmentIntegralMatchesQuadrature) {
    const Real h = 0.026;
    const IntegralKernel<2> ks[3] = {integralKernel(WendlandC2<2>(h)), integralKernel(CubicSpline<2>(h)),
                                     integralKernel(QuinticSpline<2>(h))};
    const Vec2 n{0, 1};
    Real worst = 0;
    int nonzero = 0;
    for (const auto& K : ks)
        for (int id = 0; id <= 40; ++id)
            for (int it = -12; it <= 12; ++it) {
                const Real d = (id == 0 ? 0 : (id < 5 ? 1e-3 * id : 0.08 * id)) * h;
                const Vec2 x{0.23 * it * h, d};
                for (Real len : {Real(0.3) * h, Real(1.0) * h, Real(7.0) * h}) {
                    const Vec2 a{0.1 * h + len, 0}, b{0.1 * h, 0};   // normal (0, 1)
                    const Real ref = wIntegralSegment(K, x, a, b, n);
                    const Real got = wIntegralSegmentClosed(K, integral::kernelCoefficientCount(K), x, a, b, n);
                    // the end-point form of the boundary pass (F(t_b) - F(t_a), shared end points)
                    const Real ends = wIntegralSegmentByEnds(K, integral::kernelCoefficientCount(K), x, a, b, n);
                    worst = std::max({worst, std::fabs(got - ref) * h, std::fabs(ends - ref) * h});
                    nonzero += ref > 0;
                }
            }
    std::printf("closed-form segment integral: worst |difference| h = %.3g (%d nonzero cases)\n", double(worst), nonzero);
    EXPECT_GT(nonzero, 1000);
    EXPECT_LT(worst, 1e-10);
}

// 3-D: the same hydrostatic balance on a floor of triangles (two per dp x dp square), a lattice
// 0.3 x 0.3 x 0.14 m (dp 0.02, h/dp 1.3), checked at |x|, |y| < 0.05 within the floor's support;
// the tolerance is derived as in 2-D from the lattice's own gradient defect delta0_i.
TEST(IntegralBoundary3D, HydrostaticLatticeAtRest) {
    const Real dp = 0.02, H = 0.14, g = 9.81, rho0 = 1000;
    PhysicsParameters<3> prm;
    prm.rho0 = rho0;
    prm.gamma = 7;
    prm.c0 = 10 * std::sqrt(g * H);
    prm.B = prm.c0 * prm.c0 * rho0 / prm.gamma;
    prm.gravity = Vec3{0, 0, -g};
    prm.h = 1.3 * dp;
    prm.eta2 = 0.01 * prm.h * prm.h;
    prm.alpha = 0.01;
    const TaitEquationOfState eos{prm.rho0, prm.gamma, prm.B, prm.c0};
    BoundaryElementSet<3> e;
    e.patches = {"floor"};
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j) {
            const Real x0 = -0.2 + i * dp, y0 = -0.2 + j * dp;
            const Vec3 a{x0, y0, 0}, b{x0 + dp, y0, 0}, c{x0 + dp, y0 + dp, 0}, d{x0, y0 + dp, 0};
            e.add({a, b, c}, 0);   // counter-clockwise seen from above: normal +z, into the fluid
            e.add({a, c, d}, 0);
        }
    ParticleSet<3> P;
    const int n = 15, nz = int(std::lround(H / dp));
    std::int64_t id = 0;
    for (int iz = 0; iz < nz; ++iz)
        for (int iy = 0; iy < n; ++iy)
            for (int ix = 0; ix < n; ++ix) {
                const Vec3 x{-0.15 + (ix + 0.5) * dp, -0.15 + (iy + 0.5) * dp, (iz + 0.5) * dp};
                const Real rho = eos.density(rho0 * g * (H - x[2]));
                P.push_back(x, Vec3{0, 0, 0}, rho, rho * dp * dp * dp, prm.h, ParticleType::fluid, id++);
            }
    const Vec3 lo{-0.25, -0.25, -0.05}, hi{0.25, 0.25, H + 0.1};
    Schemes s;
    s.boundary = BoundaryType::integral;
    s.densityDiffusion = DensityDiffusionType::none;
    ViscositySettings vs;
    IntegralBoundary<3> boundary(e, lo, hi);
    const auto model = makeIntegralForceModel<3>(s, vs, prm, &boundary);
    CellGrid<3> grid;
    grid.setup(lo, hi, model->support() * Real(1.05), 2);
    const ParticleSet<3> Q = sph::testing::sortedByCell(grid, P, true);
    std::vector<Real> p, c;
    sph::testing::pressureAndSoundSpeed(Q, eos, p, c);
    ForceResult<3> out;
    model->evaluate(ForceInput<3>{Q, p, c, grid, prm, nullptr}, out);
    const WendlandC2<3> W(prm.h);
    const IntegralKernel<3> K = integralKernel(W);
    Real worstRatio = 0, maxAcc = 0, minGamma = 1;
    int checked = 0;
    for (std::size_t i = 0; i < Q.size(); ++i) {
        const Vec3 xi = Q.x[i];
        if (std::fabs(xi[0]) > 0.05 || std::fabs(xi[1]) > 0.05 || xi[2] > K.R) continue;
        Vec3 lat = Vec3::zero();
        for (std::size_t j = 0; j < Q.size(); ++j) {
            const Vec3 xij = xi - Q.x[j];
            const Real rr = norm(xij);
            if (rr > 0 && rr < W.support()) lat += (dp * dp * dp * W.F(rr)) * xij;
        }
        const Real gam = gammaAt<3>(K, xi, e);
        const Real delta0 = norm(lat - gradGammaAt<3>(K, xi, e));
        const Real tol = (2 * p[i] / Q.rho[i]) * delta0 / gam + Real(0.1) * g;
        worstRatio = std::max(worstRatio, norm(out.acc[i]) / tol);
        maxAcc = std::max(maxAcc, norm(out.acc[i]));
        minGamma = std::min(minGamma, gam);
        EXPECT_NEAR(boundary.gamma()[i], gam, 1e-10);   // first evaluation: exact
        ++checked;
    }
    std::printf("3-D h/dp 1.3: %d near-floor particles, max |a| = %.4g m/s^2 (%.3g g), min gamma %.4f, worst |a|/tol %.3f\n",
                checked, double(maxAcc), double(maxAcc / g), double(minGamma), double(worstRatio));
    EXPECT_GT(checked, 20);
    EXPECT_LT(worstRatio, 1);
    EXPECT_GT(minGamma, 0.5);
    EXPECT_LT(minGamma, 0.99);
}

// The closed-form c_s of a segment (gammaDefectSegmentClosed, the boundary pass's exact gamma in
// 2-D) against the adaptive quadrature of gammaDefectSegment, on both sides of the wall, on it,
// at the knots (d = h, 2h: the piece of an interval through the foot) and beyond the support,
// for the three kernels: the same value to 1e-13, the quadrature's tolerance (measured 4.4e-15).
TEST(IntegralBoundary2D, ClosedFormSegmentDefectMatchesQuadrature) {
    const Real h = 0.026;
    const IntegralKernel<2> ks[3] = {integralKernel(WendlandC2<2>(h)), integralKernel(CubicSpline<2>(h)),
                                     integralKernel(QuinticSpline<2>(h))};
    const Vec2 n{0, 1};
    Real worst = 0;
    int nonzero = 0;
    for (const auto& K : ks) {
        const int ncM = integral::defectCoefficientCount(K);
        for (int id = -10; id <= 40; ++id)
            for (int it = -12; it <= 12; ++it) {
                const Real d = (id == 0 ? 0 : (std::abs(id) < 5 ? 1e-3 * id : 0.08 * id)) * h;   // 0.08 * 25 = 2
                const Vec2 x{0.23 * it * h, d};
                for (Real len : {Real(0.3) * h, Real(1.0) * h, Real(7.0) * h}) {
                    const Vec2 a{0.1 * h + len, 0}, b{0.1 * h, 0};   // normal (0, 1)
                    const Real ref = gammaDefectSegment(K, x, a, b, n);
                    worst = std::max(worst, std::fabs(gammaDefectSegmentClosed(K, ncM, x, a, b, n) - ref));
                    nonzero += ref != 0;
                }
            }
    }
    std::printf("closed-form segment c_s: worst |difference| = %.3g (%d nonzero cases)\n", double(worst), nonzero);
    EXPECT_GT(nonzero, 3000);
    EXPECT_LT(worst, 1e-13);
}
