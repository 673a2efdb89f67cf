// INTEGRAL wall condition, geometric core (boundary/IntegralGamma.h, IntegralKernel.h):
// gamma and grad gamma from boundary elements against exact values (1 deep inside, 1/2 on a
// flat wall, 1/4 at a 2-D right-angle corner, 1/8 at a box corner, 1/4 on a box edge) and
// against an independent reference: a direct composite Gauss quadrature of W over the fluid
// region in Cartesian cells (no boundary elements, no divergence theorem).
#include "boundary/IntegralGamma.h"

#include "bodies/TestIcosphere.h"
#include "geometry/BoundaryElements.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

using namespace sph;

namespace {

constexpr double h = 0.02;   // a typical case: dp = 0.01, h/dp = 2

// ----------------------------------------------------------- independent reference
// int over the box [lo, hi] (the fluid) of W(|x - y|) dy by a tensor Gauss-Legendre rule on
// `cells` cells per unit R along each axis, the cell grid broken at x (where W is least
// smooth) and clipped to the support box. Its error comes from the cells the support
// sphere cuts (W is C^3 there for Wendland C2, C^2 for the splines); measured by refining
// (100..800 cells per R in 2-D, 20..80 in 3-D) the reference and the element formulas agree
// to 1e-13 (Wendland C2) and 2e-11 (cubic spline, 20 cells per R), so the tolerances below
// (1e-10 in 2-D, 1e-9 in 3-D) are far inside the 1e-4 the INTEGRAL condition asks for.
template <int D>
double referenceGamma(const std::function<double(double)>& W, double R, const Vec<D>& x,
                      const Vec<D>& lo, const Vec<D>& hi, int cellsPerR) {
    static const double gx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
    static const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
    // Per axis: the list of (node, weight).
    std::vector<std::pair<double, double>> nodes[D];
    for (int k = 0; k < D; ++k) {
        const double a = std::max(lo[k], x[k] - R), b = std::min(hi[k], x[k] + R);
        for (auto [s, t] : {std::pair{a, std::clamp(x[k], a, b)}, std::pair{std::clamp(x[k], a, b), b}}) {
            if (!(t > s)) continue;
            const int n = std::max(1, int(std::ceil((t - s) / R * cellsPerR)));
            const double dc = (t - s) / n;
            for (int c = 0; c < n; ++c)
                for (int g = 0; g < 4; ++g)
                    nodes[k].push_back({s + dc * (c + 0.5 + 0.5 * gx[g]), 0.5 * dc * gw[g]});
        }
    }
    double sum = 0;
    if constexpr (D == 2) {
        for (auto [px, wx] : nodes[0])
            for (auto [py, wy] : nodes[1]) sum += wx * wy * W(std::hypot(px - x[0], py - x[1]));
    } else {
        for (auto [px, wx] : nodes[0])
            for (auto [py, wy] : nodes[1]) {
                const double dxy2 = (px - x[0]) * (px - x[0]) + (py - x[1]) * (py - x[1]);
                if (dxy2 >= R * R) continue;
                for (auto [pz, wz] : nodes[2])
                    sum += wx * wy * wz * W(std::sqrt(dxy2 + (pz - x[2]) * (pz - x[2])));
            }
    }
    return sum;
}

template <int D>
Vec<D> vec(std::initializer_list<double> v) {
    Vec<D> r;
    int k = 0;
    for (double c : v) r[k++] = c;
    return r;
}

template <int D>
BoundaryElementSet<D> tank(const Vec<D>& lo, const Vec<D>& hi, double dp, unsigned open = 0) {
    BoundaryElementSet<D> e;
    geometry::appendBoxTankElements<D>("tank", lo, hi, open, dp, e);
    return e;
}

// ------------------------------------------------------------------- kernel moments

template <template <int> class Kern, int Dim>
struct KCase {
    static constexpr int D = Dim;
    using Kernel = Kern<Dim>;
};

template <class C>
class IntegralKernelTest : public ::testing::Test {};
using KCases = ::testing::Types<KCase<WendlandC2, 2>, KCase<WendlandC2, 3>, KCase<CubicSpline, 2>,
                                KCase<CubicSpline, 3>, KCase<QuinticSpline, 2>, KCase<QuinticSpline, 3>>;
TYPED_TEST_SUITE(IntegralKernelTest, KCases);

// Simpson's rule on n (even) intervals.
double simpson(const std::function<double(double)>& f, double a, double b, int n) {
    const double dx = (b - a) / n;
    double s = f(a) + f(b);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * f(a + i * dx);
    return s * dx / 3;
}

// The piecewise polynomials reproduce lib/kernels' W; M, P, Q match a Simpson quadrature of
// their defining integrals (2e5 intervals: error ~ 1e-14 away from the knots, ~1e-11 from
// the knots where the integrand's derivatives jump); the kernel normalisation makes M(R) = 1.
TYPED_TEST(IntegralKernelTest, MomentsMatchQuadrature) {
    constexpr int D = TypeParam::D;
    const typename TypeParam::Kernel W(h);
    const IntegralKernel<D> K = integralKernel(W);
    EXPECT_DOUBLE_EQ(K.R, W.support());
    for (double q = 0; q <= K.qR + 0.2; q += 0.01)
        EXPECT_NEAR(K.W(q * h), W.W(q * h), 1e-13 * W.W(0)) << q;
    EXPECT_NEAR(K.M(K.R), 1, 1e-12);
    const double omega = D == 2 ? 2 * std::numbers::pi : 4 * std::numbers::pi;
    for (double q : {0.3, 0.99, 1.0, 1.5, 2.0, 2.7}) {
        const double r = std::min(q * h, K.R);
        const double M = simpson([&](double s) { return omega * std::pow(s, D - 1) * W.W(s); }, 0, r, 200000);
        EXPECT_NEAR(K.M(r), M, 1e-10) << q;
        const double P = simpson([&](double s) { return W.W(s) * s; }, 0, r, 200000);
        EXPECT_NEAR(K.P(r), P, 1e-10 * K.P(K.R)) << q;
        if (D == 3) {
            const double Q = simpson([&](double s) { return s > 0 ? K.M(s) / (s * s) : 0.0; }, 0, r, 200000);
            EXPECT_NEAR(K.Q(r), Q, 1e-9 / h) << q;
        }
    }
}

// On a flat wall gamma is exactly 1/2 with every kernel (the support is cut in half), and
// deep inside exactly 1.
TYPED_TEST(IntegralKernelTest, HalfOnFlatWallOneInside) {
    constexpr int D = TypeParam::D;
    const IntegralKernel<D> K = integralKernel(typename TypeParam::Kernel(h));
    Vec<D> lo = Vec<D>::zero(), hi;
    for (int k = 0; k < D; ++k) hi[k] = 10 * h;
    const auto e = tank<D>(lo, hi, 0.7 * h);
    Vec<D> c = hi * 0.5;
    EXPECT_EQ(gammaAt(K, c, e), 1.0);
    EXPECT_EQ(norm(gradGammaAt(K, c, e)), 0.0);
    Vec<D> onWall = c;
    onWall[D - 1] = 0;
    EXPECT_NEAR(gammaAt(K, onWall, e), 0.5, 1e-12);
    onWall[D - 1] = 1e-12 * h;
    EXPECT_NEAR(gammaAt(K, onWall, e), 0.5, 1e-10);
    // Against the direct quadrature a little way in (tolerance: the reference's error).
    Vec<D> x = c;
    x[D - 1] = 0.6 * h;
    const typename TypeParam::Kernel W(h);
    const double ref = referenceGamma<D>([&](double r) { return W.W(r); }, K.R, x, lo, hi, D == 2 ? 200 : 40);
    EXPECT_NEAR(gammaAt(K, x, e), ref, D == 2 ? 1e-10 : 1e-9);
}

// ------------------------------------------------------------------- 2-D

TEST(IntegralGamma2D, CornerIsAQuarter) {
    const IntegralKernel<2> K = integralKernel(WendlandC2<2>(h));
    const auto e = tank<2>(vec<2>({0, 0}), vec<2>({8 * h, 6 * h}), 0.5 * h);
    // The corner value is the limit from inside (the limit at a corner depends on the
    // direction; along the bisector it is the quarter the support keeps).
    EXPECT_NEAR(gammaAt(K, vec<2>({1e-12 * h, 1e-12 * h}), e), 0.25, 1e-10);
    EXPECT_NEAR(gammaAt(K, vec<2>({1e-12 * h, 2e-12 * h}), e), 0.25, 1e-10);
    // Off the corner: the direct quadrature.
    const WendlandC2<2> W(h);
    for (auto p : {vec<2>({0.3 * h, 0.7 * h}), vec<2>({1.1 * h, 0.2 * h}), vec<2>({1.5 * h, 1.5 * h}),
                   vec<2>({0, 0.9 * h})}) {
        const double ref = referenceGamma<2>([&](double r) { return W.W(r); }, K.R, p,
                                             vec<2>({0, 0}), vec<2>({8 * h, 6 * h}), 200);
        EXPECT_NEAR(gammaAt(K, p, e), ref, 1e-10) << p[0] / h << " " << p[1] / h;
    }
}

// Exact integration over each element: the element size does not matter on straight walls.
TEST(IntegralGamma2D, IndependentOfElementSize) {
    const IntegralKernel<2> K = integralKernel(WendlandC2<2>(h));
    const auto fine = tank<2>(vec<2>({0, 0}), vec<2>({8 * h, 6 * h}), 0.23 * h);
    const auto coarse = tank<2>(vec<2>({0, 0}), vec<2>({8 * h, 6 * h}), 3.1 * h);
    for (auto p : {vec<2>({0.3 * h, 0.7 * h}), vec<2>({4 * h, 0.05 * h}), vec<2>({7.5 * h, 5.9 * h})}) {
        EXPECT_NEAR(gammaAt(K, p, fine), gammaAt(K, p, coarse), 1e-12);
        EXPECT_NEAR(norm(gradGammaAt(K, p, fine) - gradGammaAt(K, p, coarse)), 0, 1e-10 / h);
    }
}

// A floor rotated by 30 degrees and cut into segments of random lengths gives the same gamma
// as the axis-aligned floor at the same distance (the formulas use only the local frame).
TEST(IntegralGamma2D, RotatedIrregularWall) {
    const IntegralKernel<2> K = integralKernel(WendlandC2<2>(h));
    const auto box = tank<2>(vec<2>({-20 * h, 0}), vec<2>({20 * h, 20 * h}), 0.5 * h, faceXMin | faceXMax | faceYMax);
    const double th = std::numbers::pi / 6;
    const Vec2 t{{std::cos(th), std::sin(th)}}, n{{-std::sin(th), std::cos(th)}};
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> len(0.05 * h, 1.5 * h);
    BoundaryElementSet<2> e;
    e.patches = {"floor"};
    for (double s = 20 * h; s > -20 * h;) {   // travel in -t so that the right normal is +n
        const double s1 = std::max(-20 * h, s - len(rng));
        e.add({t * s, t * s1}, 0);
        s = s1;
    }
    ASSERT_NEAR(dot(e.normal[0], n), 1, 1e-14);
    for (double y : {0.0, 1e-9 * h, 0.37 * h, 1.2 * h, 1.99 * h})
        for (double along : {0.0, 0.313 * h}) {
            const Vec2 p = t * along + n * y;
            EXPECT_NEAR(gammaAt(K, p, e), gammaAt(K, vec<2>({along, y}), box), 1e-11) << y / h;
            EXPECT_NEAR(dot(gradGammaAt(K, p, e), n), gradGammaAt(K, vec<2>({along, y}), box)[1], 1e-9 / h);
        }
}

// grad gamma = sum_s (int_s W) n_s is the gradient of gamma: central differences with
// step 1e-5 h (truncation ~1e-10, round-off ~1e-11 relative to 1/h).
TEST(IntegralGamma2D, GradientIsDerivativeOfGamma) {
    const IntegralKernel<2> K = integralKernel(WendlandC2<2>(h));
    const auto e = tank<2>(vec<2>({0, 0}), vec<2>({8 * h, 6 * h}), 0.5 * h);
    const double d = 1e-5 * h;
    for (auto p : {vec<2>({0.3 * h, 0.7 * h}), vec<2>({1.3 * h, 0.4 * h}), vec<2>({4 * h, 1.0 * h})}) {
        const Vec2 g = gradGammaAt(K, p, e);
        for (int k = 0; k < 2; ++k) {
            Vec2 a = p, b = p;
            a[k] += d;
            b[k] -= d;
            EXPECT_NEAR(g[k], (gammaAt(K, a, e) - gammaAt(K, b, e)) / (2 * d), 1e-6 / h) << k;
        }
    }
    // On a flat wall: |grad gamma| = int_line W = W's 1-D marginal at 0, > 0, along +n.
    const Vec2 g0 = gradGammaAt(K, vec<2>({4 * h, 0}), e);
    EXPECT_NEAR(g0[0], 0, 1e-14 / h);
    EXPECT_GT(g0[1], 0);
}

// ------------------------------------------------------------------- 3-D

TEST(IntegralGamma3D, CornerEdgeAndOffCorner) {
    const IntegralKernel<3> K = integralKernel(WendlandC2<3>(h));
    const Vec3 lo = vec<3>({0, 0, 0}), hi = vec<3>({6 * h, 5 * h, 4 * h});
    const auto e = tank<3>(lo, hi, 0.6 * h);
    EXPECT_NEAR(gammaAt(K, vec<3>({1e-12 * h, 1e-12 * h, 1e-12 * h}), e), 0.125, 1e-10);
    EXPECT_NEAR(gammaAt(K, vec<3>({1e-12 * h, 1e-12 * h, 2 * h}), e), 0.25, 1e-10);
    EXPECT_NEAR(gammaAt(K, vec<3>({3 * h, 2.5 * h, 0}), e), 0.5, 1e-12);
    EXPECT_NEAR(gammaAt(K, vec<3>({3 * h, 2.5 * h, 2 * h}), e), 1.0, 1e-12);
    const WendlandC2<3> W(h);
    for (auto p : {vec<3>({0.4 * h, 0.6 * h, 0.8 * h}), vec<3>({1.5 * h, 0.3 * h, 1.1 * h})}) {
        const double ref = referenceGamma<3>([&](double r) { return W.W(r); }, K.R, p, lo, hi, 40);
        EXPECT_NEAR(gammaAt(K, p, e), ref, 1e-9) << p[0] / h << " " << p[1] / h << " " << p[2] / h;
    }
}

// A square floor triangulated two ways (split along either diagonal, and as a fan about a
// random interior point, rotated in space) gives the same gamma: this exercises feet near
// and on element edges and vertices, where the wedge decomposition degenerates.
TEST(IntegralGamma3D, TriangulationAndRotationInvariant) {
    const IntegralKernel<3> K = integralKernel(WendlandC2<3>(h));
    const double L = 3 * h;
    // Rotation: about the axis (1, 2, 3)/|.| by 0.8 rad (Rodrigues).
    Vec3 ax{{1, 2, 3}};
    ax *= 1 / norm(ax);
    const double c = std::cos(0.8), s = std::sin(0.8);
    auto rot = [&](const Vec3& v) {
        return v * c + integral::cross(ax, v) * s + ax * (dot(ax, v) * (1 - c));
    };
    const Vec3 A{{-L, -L, 0}}, B{{L, -L, 0}}, C{{L, L, 0}}, Dd{{-L, L, 0}};
    BoundaryElementSet<3> diag1, diag2, fan;
    diag1.patches = diag2.patches = fan.patches = {"floor"};
    diag1.add({A, B, C}, 0);
    diag1.add({A, C, Dd}, 0);
    diag2.add({A, B, Dd}, 0);
    diag2.add({B, C, Dd}, 0);
    const Vec3 F{{0.37 * h, -0.21 * h, 0}};
    const Vec3 ring[4] = {A, B, C, Dd};
    for (int i = 0; i < 4; ++i) fan.add({rot(F), rot(ring[i]), rot(ring[(i + 1) % 4])}, 0);
    ASSERT_NEAR(norm(fan.normal[0] - rot(Vec3{{0, 0, 1}})), 0, 1e-14);
    for (const Vec3& p : {Vec3{{0, 0, 0.3 * h}}, Vec3{{0.5 * h, 0.5 * h + 1e-9 * h, 0.7 * h}},
                          Vec3{{0.37 * h, -0.21 * h, 0.05 * h}}, Vec3{{L, 0.2 * h, 0.4 * h}},
                          Vec3{{1.0 * h, 1.0 * h, 1e-7 * h}}, Vec3{{-L - 0.3 * h, 0.1 * h, 0.2 * h}}}) {
        const double g1 = gammaAt(K, p, diag1);
        EXPECT_NEAR(gammaAt(K, p, diag2), g1, 1e-11);
        EXPECT_NEAR(gammaAt(K, rot(p), fan), g1, 1e-11);
        EXPECT_NEAR(norm(gradGammaAt(K, p, diag2) - gradGammaAt(K, p, diag1)), 0, 1e-9 / h);
        EXPECT_NEAR(norm(gradGammaAt(K, rot(p), fan) - rot(gradGammaAt(K, p, diag1))), 0, 1e-9 / h);
    }
}

// A tessellated sphere as an obstacle (fluid outside): general triangles at every position
// and orientation. (a) The mesh's own triangles and their subdivision into elements <= 0.3 h
// give the same gamma and grad gamma (each element is integrated exactly, so only
// round-off differs); (b) the polyhedron is convex, so it lies beyond the tangent plane of its
// nearest face: 1 >= gamma >= gamma of that half-space at the same distance; (c) grad gamma is
// the derivative of gamma.
TEST(IntegralGamma3D, CurvedObstacle) {
    const IntegralKernel<3> K = integralKernel(WendlandC2<3>(h));
    const auto sphere = test::icosphere(3 * h, 4);
    BoundaryElementSet<3> mesh, fine;
    mesh.patches = {"sphere"};
    for (const auto& t : sphere.triangles) {
        std::array<Vec3, 3> v;
        for (int i = 0; i < 3; ++i) v[i] = Vec3{{sphere.points[t[i]][0], sphere.points[t[i]][1], sphere.points[t[i]][2]}};
        mesh.add(v, 0);
    }
    geometry::appendSurfaceElements(sphere, 0.3 * h, fine);
    ASSERT_GT(fine.size(), 4 * mesh.size());
    const auto floor = tank<3>(vec<3>({-5 * h, -5 * h, 0}), vec<3>({5 * h, 5 * h, 5 * h}), h,
                               faceXMin | faceXMax | faceYMin | faceYMax | faceZMax);
    std::mt19937 rng(11);
    std::normal_distribution<double> g(0, 1);
    std::uniform_real_distribution<double> u(0.01, 2.2);
    for (int k = 0; k < 12; ++k) {
        Vec3 dir{{g(rng), g(rng), g(rng)}};
        dir *= 1 / norm(dir);
        const Vec3 x = dir * (3 * h + u(rng) * h);
        // Distance to the nearest face plane (x is outside the convex polyhedron).
        double delta = 1e300;
        for (std::size_t s = 0; s < mesh.size(); ++s)
            delta = std::min(delta, std::max(dot(x - mesh.vertices[s][0], mesh.normal[s]), 0.0));
        const double gm = gammaAt(K, x, mesh);
        EXPECT_NEAR(gammaAt(K, x, fine), gm, 1e-11);
        EXPECT_NEAR(norm(gradGammaAt(K, x, fine) - gradGammaAt(K, x, mesh)), 0, 1e-9 / h);
        EXPECT_LE(gm, 1 + 1e-12);
        EXPECT_GE(gm, gammaAt(K, vec<3>({0, 0, delta}), floor) - 1e-12);
        const double d = 1e-5 * h;
        const Vec3 grad = gradGammaAt(K, x, mesh);
        for (int c = 0; c < 3; ++c) {
            Vec3 a = x, b = x;
            a[c] += d;
            b[c] -= d;
            EXPECT_NEAR(grad[c], (gammaAt(K, a, mesh) - gammaAt(K, b, mesh)) / (2 * d), 1e-6 / h);
        }
    }
}

TEST(IntegralGamma3D, GradientIsDerivativeOfGamma) {
    const IntegralKernel<3> K = integralKernel(WendlandC2<3>(h));
    // A closed box: near the rim of an open face the two are not each other's gradient (the
    // wall there is a plate that ends; docs/formulation.md, eq. I-4 remarks).
    const auto e = tank<3>(vec<3>({0, 0, 0}), vec<3>({6 * h, 5 * h, 4 * h}), 0.6 * h);
    const double d = 1e-5 * h;
    for (auto p : {vec<3>({0.4 * h, 0.6 * h, 0.8 * h}), vec<3>({3 * h, 1.2 * h, 3.9 * h})}) {
        const Vec3 g = gradGammaAt(K, p, e);
        for (int k = 0; k < 3; ++k) {
            Vec3 a = p, b = p;
            a[k] += d;
            b[k] -= d;
            EXPECT_NEAR(g[k], (gammaAt(K, a, e) - gammaAt(K, b, e)) / (2 * d), 1e-6 / h) << k;
        }
    }
}

// Flat-wall profile of every 3-D quantity against the 1-D reference: for a half-space,
// gamma(z) = 1/2 + int_0^z w1(s) ds with w1(s) = 2 pi int_s^R W(r) r dr the kernel's
// marginal (Simpson, independent of the element formulas), and |grad gamma| = w1(z).
TEST(IntegralGamma3D, FlatWallProfile) {
    const WendlandC2<3> W(h);
    const IntegralKernel<3> K = integralKernel(W);
    const auto e = tank<3>(vec<3>({-4 * h, -4 * h, 0}), vec<3>({4 * h, 4 * h, 8 * h}), 0.6 * h,
                           faceXMin | faceXMax | faceYMin | faceYMax | faceZMax);
    auto w1 = [&](double z) {
        return 2 * std::numbers::pi * simpson([&](double r) { return W.W(r) * r; }, z, K.R, 20000);
    };
    for (double z : {0.1 * h, 0.5 * h, 1.0 * h, 1.7 * h}) {
        const double ref = 0.5 + simpson(w1, 0, z, 400);
        const Vec3 p{{0.1 * h, -0.2 * h, z}};
        EXPECT_NEAR(gammaAt(K, p, e), ref, 1e-9) << z / h;
        EXPECT_NEAR(gradGammaAt(K, p, e)[2], w1(z), 1e-9 / h) << z / h;
    }
}

// What gamma is for: the particle sum sum_j V_j W_ij of a fluid lattice filling the
// half-plane above a wall (cells of side dp, particles at their centres, so it is a midpoint
// rule for (I-1)) approaches gamma_i as dp/h -> 0 at second order (the midpoint rule on a C2
// integrand), for every row of particles within the support of the wall. Measured max error
// 3.1e-2, 8.9e-3, 2.1e-3 at h/dp = 1.3, 2, 4 (the seed's finding that INTEGRAL needs
// h/dp ~ 4 is this consistency error); asserted: below 3e-3 at h/dp = 4 and falling by more
// than 3x from h/dp = 2 to 4 (second order: 4x).
TEST(IntegralGamma2D, LatticeSumConvergesToGamma) {
    auto maxError = [](double hOverDp) {
        const double dp = 0.01, hh = hOverDp * dp;
        const WendlandC2<2> W(hh);
        const IntegralKernel<2> K = integralKernel(W);
        const auto e = tank<2>(vec<2>({-1, 0}), vec<2>({1, 1}), dp, faceXMin | faceXMax | faceYMax);
        const int m = int(std::ceil(W.support() / dp)) + 2;
        double err = 0;
        for (int row = 0; row + 1 < m; ++row) {
            const Vec2 x{{0, (row + 0.5) * dp}};
            double sum = 0;
            for (int i = -m; i <= m; ++i)
                for (int j = 0; j <= row + m; ++j)
                    sum += dp * dp * W.W(norm(x - Vec2{{i * dp, (j + 0.5) * dp}}));
            err = std::max(err, std::fabs(sum - gammaAt(K, x, e)));
        }
        return err;
    };
    const double e2 = maxError(2.0), e4 = maxError(4.0);
    EXPECT_LT(e4, 3e-3);
    EXPECT_GT(e2 / e4, 3.0);
}

// ----------------------------------------------------------- surface terms

// The boundary terms are built so that a constant field has no gradient and no divergence
// when the particle sums are exact (sum_j V_j grad_i W_ij = grad gamma_i): the surface term
// of a uniform pressure is 2 p/rho grad gamma, of a uniform velocity zero.
TEST(IntegralGamma, SurfaceTermsOfUniformFields) {
    const Vec2 g{{0.3, 1.7}};
    const double p = 1234, rho = 1000;
    const Vec2 t = pressureSurfaceTerm<2>(p, rho, p, rho, g);
    EXPECT_NEAR(norm(t - g * (2 * p / rho)), 0, 1e-13);
    const Vec2 u{{0.4, -0.1}};
    EXPECT_EQ(divergenceSurfaceTerm<2>(u, u, g), 0.0);
    // A wall moving towards the particle (u_s . n > 0, n into the fluid) compresses the fluid:
    // the s-term u_is . grad gamma_is is negative, so drho/dt (minus the sum) is positive.
    const Vec2 n{{0, 1}};
    EXPECT_LT(divergenceSurfaceTerm<2>(Vec2::zero(), n * 0.1, n * 0.5), 0.0);
}

} // namespace
