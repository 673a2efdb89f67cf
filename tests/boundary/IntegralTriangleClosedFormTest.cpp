// The closed-form triangle integrals (boundary/IntegralTriangleClosedForm.h) against the
// angular-quadrature versions of IntegralGamma.h (adaptive Gauss-Kronrod to 1e-13, whose own
// accuracy IntegralGammaTest checks against the exact 0.5 / 0.25 / 0.125 values).
#include "boundary/IntegralTriangleClosedForm.h"
#include "kernels/CubicSpline.h"
#include "kernels/QuinticSpline.h"
#include "kernels/WendlandC2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace sph;

namespace {

struct Worst {
    Real w = 0, c = 0;   // max |closed - quadrature|: int_s W dS times h, and c_s
    int nonzero = 0, cases = 0;
};

// Points on a lattice around (and through) the triangle, from its plane to beyond the support,
// on both sides, for three kernels (one, two and three polynomial pieces).
Worst compare(const Vec3& a, const Vec3& b, const Vec3& c, Real h) {
    const IntegralKernel<3> ks[3] = {integralKernel(WendlandC2<3>(h)), integralKernel(CubicSpline<3>(h)),
                                     integralKernel(QuinticSpline<3>(h))};
    Vec3 n = integral::cross(b - a, c - a);
    n *= 1 / norm(n);
    const Vec3 ctr = (a + b + c) * (Real(1) / 3);
    Worst out;
    for (const auto& K : ks) {
        const integral::TriangleCounts cnt = integral::triangleCounts(K);
        Vec3 u = b - a;
        u *= 1 / norm(u);
        const Vec3 v = integral::cross(n, u);
        for (int iz = -3; iz <= 14; ++iz)
            for (int iu = -9; iu <= 9; ++iu)
                for (int iv = -9; iv <= 9; ++iv) {
                    // heights 0, 1e-4 h, 1e-2 h, then steps of 0.25 h (beyond R for the last)
                    const Real z = iz <= 0 ? (iz == 0 ? 0 : -0.3 * h * (-iz)) : (iz == 1 ? 1e-4 * h : (iz == 2 ? 1e-2 * h : 0.25 * (iz - 2) * h));
                    const Vec3 x = ctr + u * (0.37 * iu * h) + v * (0.37 * iv * h) + n * z;
                    const Real wq = wIntegralTriangle(K, x, a, b, c, n);
                    const Real cq = gammaDefectTriangle(K, x, a, b, c, n);
                    Real wc, cc;
                    triangleIntegralsClosed(K, cnt, x, a, b, c, n, true, wc, cc);
                    const Real wOnly = wIntegralTriangleClosed(K, cnt, x, a, b, c, n);
                    out.w = std::max({out.w, std::fabs(wc - wq) * h, std::fabs(wOnly - wc) * h});
                    out.c = std::max(out.c, std::fabs(cc - cq));
                    out.nonzero += wq > 0;
                    ++out.cases;
                }
    }
    return out;
}

} // namespace

// Element-sized, support-sized and larger-than-support triangles, acute and obtuse: the
// closed form equals the quadrature to 1e-11 (the quadrature's own tolerance is 1e-13 per
// unit angle; the closed form's terms are O(1), so its round-off is about 1e-14).
TEST(IntegralTriangleClosedForm, MatchesQuadrature) {
    const Real h = 0.026;
    const Vec3 tris[4][3] = {
        {{0, 0, 0}, {0.4 * h, 0, 0}, {0, 0.4 * h, 0}},                    // an element of size dp
        {{0, 0, 0}, {2.1 * h, 0.3 * h, 0.1 * h}, {0.5 * h, 1.7 * h, -0.2 * h}},   // tilted, support-sized
        {{-3 * h, -2 * h, 0}, {4 * h, -1 * h, 0}, {1 * h, 5 * h, 0}},     // larger than the support
        {{0, 0, 0}, {3 * h, 0, 0}, {2.9 * h, 0.2 * h, 0.05 * h}},         // thin obtuse sliver
    };
    Real worstW = 0, worstC = 0;
    int nonzero = 0, cases = 0;
    for (const auto& t : tris) {
        const Worst r = compare(t[0], t[1], t[2], h);
        worstW = std::max(worstW, r.w);
        worstC = std::max(worstC, r.c);
        nonzero += r.nonzero;
        cases += r.cases;
    }
    std::printf("closed-form triangle: worst |dW| h = %.3g, |dc_s| = %.3g (%d of %d cases nonzero)\n",
                double(worstW), double(worstC), nonzero, cases);
    EXPECT_GT(nonzero, 10000);
    EXPECT_LT(worstW, 1e-11);
    EXPECT_LT(worstC, 1e-11);
}

// A point on the plane of a triangle that covers the whole support: c_s = 1/2 exactly
// (half the kernel's mass), int_s W dS = P(R) - P(0) times 2 pi.
TEST(IntegralTriangleClosedForm, WholeSupportOnThePlane) {
    const Real h = 0.026;
    const IntegralKernel<3> K = integralKernel(WendlandC2<3>(h));
    const auto cnt = integral::triangleCounts(K);
    const Vec3 a{-10 * h, -10 * h, 0}, b{10 * h, -10 * h, 0}, c{0, 10 * h, 0}, n{0, 0, 1};
    Real w, cs;
    triangleIntegralsClosed(K, cnt, Vec3{0, 0, 0}, a, b, c, n, true, w, cs);
    EXPECT_NEAR(cs, 0.5, 1e-13);
    EXPECT_NEAR(w * h, 2 * std::numbers::pi * (K.P(K.R) - K.P(0)) * h, 1e-13);
}

// Feet of x exactly on an edge line (the degenerate edges of edgeLine: the subtended angle is
// then summed from the other edges, triangleAngle), at the vertices, on the edges and on their
// extensions: the closed form equals the quadrature, whose angles come from atan2 of every edge
// (edgeWedge), to 1e-11 as in MatchesQuadrature. Feet 1e-13 h off an edge or a corner, on both
// sides (no edge degenerate: the angle is 2 pi or 0 from the orientations alone), against the
// closed form with the foot on the edge or corner: int_s W dS moves by |grad| 1e-13 h, below
// 1e-11, and c_s by at most 1e-13 h / (pi |z|) (the solid angle of a half-plane seen from height
// z changes at 2/z per unit of the foot's distance to its edge: 1/(2 pi z) in c_s, twice that at
// a corner). (The quadrature is not the reference there: at such feet its wedge of angle near pi
// and width 1e-13 h, 1e-4 h under x, is off by 1.6e-10, before this change as after.)
// On the plane, two triangles that split a square larger than the support give half the
// kernel's mass at its centre, where the diagonal is a degenerate edge of both.
TEST(IntegralTriangleClosedForm, FootOnEdgeLines) {
    const Real h = 0.026;
    const IntegralKernel<3> ks[2] = {integralKernel(WendlandC2<3>(h)), integralKernel(QuinticSpline<3>(h))};
    const Vec3 a{0, 0, 0}, b{0.4 * h, 0, 0}, c{0, 0.4 * h, 0}, n{0, 0, 1};
    const Real L = 0.4 * h, off = 1e-13 * h;
    const Real onLine[][2] = {{0, 0}, {L, 0}, {0, L}, {0.5 * L, 0}, {0, 0.5 * L}, {0.5 * L, 0.5 * L},   // corners, edges
                              {-0.5 * L, 0}, {1.5 * L, 0}, {0, -0.7 * L}, {-0.5 * L, 1.5 * L}};          // extensions
    // just off a point of onLine: {x, y, index of that point}
    const Real nearLine[][3] = {{0.5 * L, off, 3}, {0.5 * L, -off, 3}, {off, off, 0}, {-off, -off, 0},
                                {0.5 * L + off, 0.5 * L + off, 5}, {0.5 * L - off, 0.5 * L - off, 5}, {1.5 * L, off, 7}};
    const Real heights[] = {0, 1e-4 * h, 0.3 * h, 1.2 * h, -0.5 * h};
    Real worstW = 0, worstC = 0, worstNearW = 0, worstNearC = 0;
    int cases = 0;
    for (const auto& K : ks) {
        const auto cnt = integral::triangleCounts(K);
        for (Real z : heights) {
            for (const auto& f : onLine) {
                const Vec3 x{f[0], f[1], z};
                Real wc, cc;
                triangleIntegralsClosed(K, cnt, x, a, b, c, n, true, wc, cc);
                worstW = std::max(worstW, std::fabs(wc - wIntegralTriangle(K, x, a, b, c, n)) * h);
                worstC = std::max(worstC, std::fabs(cc - gammaDefectTriangle(K, x, a, b, c, n)));
                ++cases;
            }
            for (const auto& f : nearLine) {
                if (z == 0) continue;   // on the plane c_s jumps across an edge
                const auto& g = onLine[int(f[2])];
                Real wc, cc, w0, c0;
                triangleIntegralsClosed(K, cnt, Vec3{f[0], f[1], z}, a, b, c, n, true, wc, cc);
                triangleIntegralsClosed(K, cnt, Vec3{g[0], g[1], z}, a, b, c, n, true, w0, c0);
                worstNearW = std::max(worstNearW, std::fabs(wc - w0) * h);
                worstNearC = std::max(worstNearC, std::fabs(cc - c0) / (off / (std::numbers::pi * std::fabs(z)) + 1e-13));
                ++cases;
            }
        }
        // the square [0, 2R]^2 as two triangles, x on the plane at its centre: c_s sums to 1/2
        // (half the kernel's mass), int_s W dS to 2 pi (P(R) - P(0))
        const Real S = 2 * K.R;
        const Vec3 p0{0, 0, 0}, p1{S, 0, 0}, p2{S, S, 0}, p3{0, S, 0};
        Real w1, c1, w2, c2;
        const Vec3 mid{0.5 * S, 0.5 * S, 0};
        triangleIntegralsClosed(K, cnt, mid, p0, p1, p2, n, true, w1, c1);
        triangleIntegralsClosed(K, cnt, mid, p0, p2, p3, n, true, w2, c2);
        EXPECT_NEAR(c1 + c2, 0.5, 1e-13);
        EXPECT_NEAR((w1 + w2) * h, 2 * std::numbers::pi * (K.P(K.R) - K.P(0)) * h, 1e-13);
    }
    std::printf("feet on edge lines: worst |dW| h = %.3g, |dc_s| = %.3g; 1e-13 h off: |dW| h %.3g, |dc_s| / bound %.3g (%d cases)\n",
                double(worstW), double(worstC), double(worstNearW), double(worstNearC), cases);
    EXPECT_LT(worstW, 1e-11);
    EXPECT_LT(worstC, 1e-11);
    EXPECT_LT(worstNearW, 1e-11);
    EXPECT_LT(worstNearC, 1);
}
