// The INTEGRAL impermeability safeguard next to a body thinner than the kernel support
// (boundary/IntegralBoundary.cpp; docs/boundary-conditions.md "INTEGRAL", safeguard).
//
// The scene is the SPHERIC 2 obstacle at dp 0.06 (Kleefsman et al. 2005): a box 0.161 m deep,
// h = 1.3 dp, support R = 2h = 0.156 m; one element per face (2-D: a segment, 3-D: two
// triangles), as an STL facet gives, so the far face's element is within reach of a particle in
// front of the near face. At rest, with p = 0 and no gravity, the boundary pass's surface
// acceleration S_i is the safeguard's alone: (c0^2/dp) gamma_i q^2 n, q = 1 - d/d0 (at most 2),
// d the signed distance to the nearest face, d0 = dp/4.
// Before the fix the safeguard took the element of smallest *signed* distance: the far face
// (d = -0.19 m behind it for a particle dp/2 in front of the near face) gave q = 13.7 and
// 5e6 m/s^2 through the body; SPHERIC 2 at dp 0.06 stopped at t = 0.476 s with rho = -2735
// (case test physics_integral_spheric2).
#include "boundary/IntegralBoundary.h"
#include "boundary/IntegralKernel.h"
#include "kernels/WendlandC2.h"
#include "physics/TaitEquationOfState.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sph;

namespace {

constexpr Real dp = 0.06, depth = 0.161, side = 0.4;   // box [0, depth] x [0, side]^(D-1)
constexpr Real d0 = dp / 4;

// The box's faces with outward normals (into the fluid).
template <int D>
BoundaryElementSet<D> box() {
    BoundaryElementSet<D> e;
    e.patches = {"obstacle"};
    if constexpr (D == 2) {
        // counter-clockwise: BoundaryElementSet::add's normal (t1, -t0)/|t| points outward
        const Vec2 c[4] = {{0, 0}, {depth, 0}, {depth, side}, {0, side}};
        for (int k = 0; k < 4; ++k) e.add({c[k], c[(k + 1) % 4]}, 0);
    } else {
        const Vec3 hi{depth, side, side}, mid = hi * Real(0.5);
        auto corner = [&](int bits) { return Vec3{bits & 1 ? depth : 0, bits & 2 ? side : 0, bits & 4 ? side : 0}; };
        // the six faces as corner bit patterns (a quad a b c d, in cyclic order)
        const int f[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
        for (const auto& q : f) {
            Vec3 a = corner(q[0]), b = corner(q[1]), c = corner(q[2]), d = corner(q[3]);
            const Vec3 e1 = b - a, e2 = c - a;
            const Vec3 n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
            if (dot(n, a - mid) < 0) std::swap(b, d);   // order so that the normal points outward
            e.add({a, b, c}, 0);
            e.add({a, c, d}, 0);
        }
    }
    return e;
}

struct Pass {
    Vec<3> acc{0, 0, 0};   // S_i (components beyond D zero)
    Real gamma = 0;
    std::size_t repelled = 0;
};

// One fluid particle at x = depth + d (in front of the face x = depth for d > 0, inside the box
// for d < 0), mid-height, at rest, p = 0: the boundary pass's S_i and gamma_i.
template <int D>
Pass onePass(Real d) {
    PhysicsParameters<D> prm;
    prm.rho0 = 1000;
    prm.gamma = 7;
    prm.c0 = 46.03;   // the SPHERIC 2 case's c0
    prm.B = prm.c0 * prm.c0 * prm.rho0 / prm.gamma;
    prm.gravity = Vec<D>::zero();
    prm.h = Real(1.3) * dp;
    const WendlandC2<D> W(prm.h);
    Vec<D> lo, hi, x;
    for (int k = 0; k < D; ++k) {
        lo[k] = -0.5;
        hi[k] = side + 0.5;
        x[k] = side / 2;
    }
    x[0] = depth + d;
    IntegralBoundary<D> b(box<D>(), lo, hi);
    b.setKernel(integralKernel(W));
    b.setSafetyDistance(d0);
    ParticleSet<D> P;
    P.push_back(x, Vec<D>::zero(), prm.rho0, prm.rho0 * std::pow(dp, Real(D)), prm.h, ParticleType::fluid, 0);
    CellGrid<D> grid;
    grid.setup(lo, hi, W.support() * Real(1.05), 1);
    std::vector<std::uint32_t> perm;
    grid.sort(P.x, perm);
    const std::vector<Real> p(1, Real(0));
    const IntegralInput<D>& in = b.update(P, p, grid, prm);
    Pass r;
    for (int k = 0; k < D; ++k) r.acc[k] = in.surfaceAcc[0][k];
    r.gamma = in.gamma[0];
    r.repelled = b.repelledCount();
    return r;
}

template <int D>
void checkSafeguard() {
    const Real strength = Real(46.03) * Real(46.03) / dp;   // c0^2 / dp
    // dp/2 in front of the near face (where particles sit at rest): outside d0 of it, so no
    // push at all, whatever the far face 0.191 m behind (old code: 6e6 m/s^2 along -x).
    {
        const Pass r = onePass<D>(dp / 2);
        EXPECT_EQ(r.repelled, 0u);
        EXPECT_EQ(norm(r.acc), 0) << "S = " << r.acc[0] << " " << r.acc[1] << " " << r.acc[2];
    }
    // Inside d0 of the near face, in front of it and behind it (crossed it in a step), and 2 d0
    // behind it (q capped at 2): pushed out along the near face's normal +x with
    // (c0^2/dp) gamma q^2 (round-off: 1e-12 relative). The old code took the far face
    // (d = -0.154, -0.146, -0.131 m) and pushed the particle along -x.
    const Real ds[3] = {d0 / 2, -d0 / 2, -2 * d0};
    const Real qs[3] = {Real(0.5), Real(1.5), Real(2)};
    for (int k = 0; k < 3; ++k) {
        const Pass r = onePass<D>(ds[k]);
        const Real expected = strength * r.gamma * qs[k] * qs[k];
        EXPECT_EQ(r.repelled, 1u) << "d = " << ds[k];
        EXPECT_NEAR(r.acc[0], expected, 1e-12 * expected) << "d = " << ds[k];
        EXPECT_NEAR(r.acc[1], 0, 1e-12 * expected) << "d = " << ds[k];
        EXPECT_NEAR(r.acc[2], 0, 1e-12 * expected) << "d = " << ds[k];
        EXPECT_GT(r.gamma, 0.1);   // gamma is finite there (the clamp is 0.1)
    }
}

} // namespace

TEST(IntegralSafeguard2D, NearestFaceOfABodyThinnerThanTheSupport) { checkSafeguard<2>(); }
TEST(IntegralSafeguard3D, NearestFaceOfABodyThinnerThanTheSupport) { checkSafeguard<3>(); }
