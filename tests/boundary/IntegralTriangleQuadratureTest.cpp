// The 7-point rule for int_s W dS (boundary/IntegralTriangleQuadrature.h) against the closed
// form (boundary/IntegralTriangleClosedForm.h, itself checked against adaptive quadrature to
// 1e-13 in IntegralTriangleClosedFormTest), on the wall tessellations sphPreProcess makes
// (box faces: squares of side dp/sqrt(2) cut in two; surfaces: triangles with edges up to dp),
// through the same choice the boundary pass makes (the rule only within its limits of use,
// the closed form elsewhere).
#include "boundary/IntegralTriangleClosedForm.h"
#include "boundary/IntegralTriangleQuadrature.h"
#include "kernels/CubicSpline.h"
#include "kernels/QuinticSpline.h"
#include "kernels/WendlandC2.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace sph;

namespace {

struct Tri {
    Vec3 a, b, c, n, centre;
    Real area, radius;
};

Tri makeTri(const Vec3& a, const Vec3& b, const Vec3& c) {
    Tri t{a, b, c, integral::cross(b - a, c - a), (a + b + c) * (Real(1) / 3), 0, 0};
    t.area = Real(0.5) * norm(t.n);
    t.n *= 1 / norm(t.n);
    t.radius = std::max({norm(a - t.centre), norm(b - t.centre), norm(c - t.centre)});
    return t;
}

// Squares of side `side` on the plane axis = 0 (normal +axis), cut in two along a diagonal,
// covering [-half, half] in the two other axes (or [0, 2 half] with fromZero, for a corner).
void addFace(std::vector<Tri>& out, int axis, Real side, int half, bool fromZero) {
    const int i1 = (axis + 1) % 3, i2 = (axis + 2) % 3;
    const int lo = fromZero ? 0 : -half, hi = fromZero ? 2 * half : half;
    for (int a = lo; a < hi; ++a)
        for (int b = lo; b < hi; ++b) {
            auto P = [&](int u, int v) {
                Vec3 p = Vec3::zero();
                p[i1] = u * side;
                p[i2] = v * side;
                return p;
            };
            out.push_back(makeTri(P(a, b), P(a + 1, b), P(a + 1, b + 1)));
            out.push_back(makeTri(P(a, b), P(a + 1, b + 1), P(a, b + 1)));
        }
}

// sum_s n_s int_s W dS (= grad gamma, eq. I-7) in closed form, and as the boundary pass takes it
// between anchors (the rule where its limits allow, on precomputed points). Returns the relative
// difference.
Real mixedAgainstClosed(const IntegralKernel<3>& K, const std::vector<Tri>& tris, const Vec3& x, Real& closedNorm,
                        int& gaussShare) {
    const auto cnt = integral::triangleCounts(K);
    const int nW = integral::polynomialCount(K.w, K.nPieces);
    Vec3 closed = Vec3::zero(), mixed = Vec3::zero();
    int inReach = 0, gauss = 0;
    for (const Tri& t : tris) {
        if (norm(x - t.centre) >= K.R + t.radius) continue;
        ++inReach;
        const Real wc = wIntegralTriangleClosed(K, cnt, x, t.a, t.b, t.c, t.n);
        closed += t.n * wc;
        const bool useGauss = t.radius <= integral::gaussMaxRadiusOverH * K.h &&
                              norm(x - t.centre) >= integral::gaussMinDistanceOverRadius * t.radius;
        gauss += useGauss;
        // the rule as the boundary pass takes it: on the points computed once per element
        mixed += t.n * (useGauss ? wIntegralTriangleGauss7Points(K, nW, x, integral::triangleGaussPoints(t.a, t.b, t.c), t.area)
                                 : wc);
    }
    closedNorm = norm(closed);
    gaussShare = inReach ? 100 * gauss / inReach : 0;
    return norm(mixed - closed) / closedNorm;
}

}  // namespace

// A flat wall, particles from 0.1 dp to 1.5 dp off it (the fluid side of the support), h/dp 1.3
// (the tutorials) and 1.5 (the 3-D tank), on both tessellations. Measured: at most 4.3e-5 (legs
// dp, h/dp 1.3); the bound is the 1e-4 for the boundary integrals. Most in-reach
// elements take the rule (at least 80 %: else the cost claim fails).
TEST(IntegralTriangleQuadrature, FlatWallGradGammaWithin1e4OfClosedForm) {
    const Real dp = 0.02;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (const Real side : {dp / std::sqrt(Real(2)), dp}) {
        std::vector<Tri> tris;
        addFace(tris, 2, side, int(std::ceil(4 * dp / side)) + 1, false);
        for (const Real hOverDp : {1.3, 1.5}) {
            const IntegralKernel<3> K = integralKernel(WendlandC2<3>(hOverDp * dp));
            Real worst = 0;
            int leastShare = 100;
            for (const Real d : {0.1, 0.25, 0.5, 0.75, 1.0, 1.5})
                for (int k = 0; k < 10; ++k) {
                    const Vec3 x{u(rng) * dp, u(rng) * dp, d * dp};
                    Real mag;
                    int share;
                    worst = std::max(worst, mixedAgainstClosed(K, tris, x, mag, share));
                    ASSERT_GT(mag, 0);
                    leastShare = std::min(leastShare, share);
                }
            std::printf("side %.3f dp, h/dp %.1f: worst relative difference %.2e, least rule share %d %%\n", side / dp,
                        hOverDp, worst, leastShare);
            EXPECT_LT(worst, 1e-4) << "side " << side / dp << " dp, h/dp " << hOverDp;
            EXPECT_GE(leastShare, 80) << "side " << side / dp << " dp, h/dp " << hOverDp;
        }
    }
}

// The corner of a box (three faces meeting, the tank's bottom corners), grad gamma as a vector:
// every particle position of the first 2 x 2 x 2 lattice sites and random ones within 1.5 dp.
TEST(IntegralTriangleQuadrature, BoxCornerGradGammaWithin1e4OfClosedForm) {
    const Real dp = 0.02, side = dp / std::sqrt(Real(2));
    std::vector<Tri> tris;
    for (int axis = 0; axis < 3; ++axis) addFace(tris, axis, side, int(std::ceil(3 * dp / side)) + 1, true);
    const IntegralKernel<3> K = integralKernel(WendlandC2<3>(Real(1.3) * dp));
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(0.1, 1.5);
    Real worst = 0;
    for (int k = 0; k < 40; ++k) {
        const Vec3 x = k < 8 ? Vec3{(0.5 + (k & 1)) * dp, (0.5 + ((k >> 1) & 1)) * dp, (0.5 + ((k >> 2) & 1)) * dp}
                             : Vec3{u(rng) * dp, u(rng) * dp, u(rng) * dp};
        Real mag;
        int share;
        worst = std::max(worst, mixedAgainstClosed(K, tris, x, mag, share));
    }
    std::printf("box corner, h/dp 1.3: worst relative difference %.2e\n", worst);
    EXPECT_LT(worst, 1e-4);
}

// The other kernels (two and three polynomial pieces, 4 and 6 coefficients: the rule's other
// instantiations) on the box tessellation at h/dp 1.3, the same bound.
TEST(IntegralTriangleQuadrature, SplineKernelsWithin1e4OfClosedForm) {
    const Real dp = 0.02, side = dp / std::sqrt(Real(2)), h = Real(1.3) * dp;
    std::vector<Tri> tris;
    addFace(tris, 2, side, int(std::ceil(5 * dp / side)) + 1, false);
    const IntegralKernel<3> ks[2] = {integralKernel(CubicSpline<3>(h)), integralKernel(QuinticSpline<3>(h))};
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (const auto& K : ks) {
        Real worst = 0;
        for (const Real d : {0.1, 0.5, 1.0, 1.5})
            for (int k = 0; k < 10; ++k) {
                Real mag;
                int share;
                worst = std::max(worst, mixedAgainstClosed(K, tris, Vec3{u(rng) * dp, u(rng) * dp, d * dp}, mag, share));
            }
        std::printf("%d-piece kernel, h/dp 1.3: worst relative difference %.2e\n", K.nPieces, worst);
        EXPECT_LT(worst, 1e-4) << K.nPieces << " pieces";
    }
}

// Outside its limits the boundary pass keeps the closed form: an element larger than
// 0.6 h, or one whose centre is nearer than 1.5 of its radius, gets the closed form, so a
// coarse triangle (edge 3 h) next to the particle is never integrated by 7 points.
TEST(IntegralTriangleQuadrature, LimitsKeepLargeAndNearElementsClosed) {
    const Real h = 0.026;
    const Tri big = makeTri(Vec3{-1.5 * h, -1.5 * h, 0}, Vec3{1.5 * h, -1.5 * h, 0}, Vec3{0, 1.5 * h, 0});
    EXPECT_GT(big.radius, integral::gaussMaxRadiusOverH * h);
    // and the rule would indeed be poor there: 7 points across a support
    const IntegralKernel<3> K = integralKernel(WendlandC2<3>(h));
    const auto cnt = integral::triangleCounts(K);
    const Vec3 x{0, 0, 0.3 * h};
    const Real closed = wIntegralTriangleClosed(K, cnt, x, big.a, big.b, big.c, big.n);
    const Real gauss = wIntegralTriangleGauss7(K, integral::polynomialCount(K.w, K.nPieces), x, big.a, big.b, big.c, big.area);
    EXPECT_GT(std::fabs(gauss - closed) / closed, 1e-2);
}

// The rule on points computed once per element (IntegralGaussPoints.h, all lanes at once, as the
// boundary pass takes it) against the rule computing its points per call: the same points, W and
// sum, so they differ only by the rounding of the point coordinates, which the compiler may
// contract differently in the two places. A coordinate of size L rounds to L 2^-53, moving q by
// L 2^-53 / h and W by at most |W'| (< 2 W(0) / h in q units for the three kernels) times that:
// with L = 2 m (the solver's tanks: triangles placed at 1-2 m here) and h = 0.026 about 1e-14
// W(0) per point; the bound 1e-13 W(0) area is ten times that. Three kernels (the three
// vectorised instantiations) and the lane-by-lane fallback (kernelW with all 12 coefficients),
// random triangles of radius up to 0.6 h (the rule's limit) and particles anywhere within the
// support of some point of the triangle.
TEST(IntegralTriangleQuadrature, PrecomputedPointsMatchRule) {
    const Real h = 0.026;
    const IntegralKernel<3> ks[3] = {integralKernel(WendlandC2<3>(h)), integralKernel(CubicSpline<3>(h)),
                                     integralKernel(QuinticSpline<3>(h))};
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> u(-1, 1);
    const Vec3 origin{1.62, 0.66, 1.2};
    for (const auto& K : ks) {
        const int nW = integral::polynomialCount(K.w, K.nPieces);
        const Real w0 = K.W(0);
        Real worst = 0, worstScalar = 0;
        int nonzero = 0;
        for (int k = 0; k < 4000; ++k) {
            Vec3 v[3];
            for (auto& p : v) p = origin + Vec3{u(rng), u(rng), u(rng)} * (Real(0.6) * h);
            const Tri t = makeTri(v[0], v[1], v[2]);
            if (!(t.area > 1e-4 * h * h)) continue;
            const Vec3 x = t.centre + Vec3{u(rng), u(rng), u(rng)} * ((K.R + t.radius) / std::sqrt(Real(3)));
            const integral::TriangleGaussPoints g = integral::triangleGaussPoints(t.a, t.b, t.c);
            const Real ref = wIntegralTriangleGauss7(K, nW, x, t.a, t.b, t.c, t.area);
            const Real pts = wIntegralTriangleGauss7Points(K, nW, x, g, t.area);
            const Real scalar = integral::wIntegralGauss7PointsScalar<integral::kMaxCoef>(K, x, g, t.area);
            nonzero += ref != 0;
            worst = std::max(worst, std::fabs(pts - ref) / (w0 * t.area));
            worstScalar = std::max(worstScalar, std::fabs(scalar - ref) / (w0 * t.area));
        }
        std::printf("%d-piece kernel: worst |difference| / (W(0) area) %.2e (vector), %.2e (lane by lane), %d of 4000 nonzero\n",
                    K.nPieces, worst, worstScalar, nonzero);
        EXPECT_GT(nonzero, 1000);   // the cases do test the kernel's support, not only zeros
        EXPECT_LT(worst, 1e-13) << K.nPieces << " pieces";
        EXPECT_LT(worstScalar, 1e-13) << K.nPieces << " pieces";
    }
}
