#pragma once
// int_s W(|x - y|) dS over a 2-D segment in closed form (eq. I-8), for the solver's boundary
// pass (boundary/IntegralBoundary.h): the same value as wIntegralSegment (IntegralGamma.h,
// adaptive Gauss-Kronrod to 1e-13) at a fraction of its cost.
// On each piece of the kernel, W(r) = sum_j w_j q^j with q = r/h, and along the segment's line
// r^2 = d^2 + t^2, so in units of h (t, d -> t/h, d/h) the integral is sum_j w_j h [I_j],
//   I_k(t) = int (d^2 + t^2)^(k/2) dt:  I_0 = t,  I_-1 = asinh(t/|d|),
//   I_k = (t r^k + k d^2 I_(k-2)) / (k + 1)                      (integration by parts)
// evaluated between the break points where r crosses a knot (the piece is fixed in between).
// Checked against wIntegralSegment in tests/boundary/IntegralBoundaryTest.cpp.

#include "boundary/IntegralGamma.h"

#include <cmath>
#include <numbers>

namespace sph {

namespace integral {

// sum_{j < nc} c_j I_j(t) for one kernel piece (d, t in units of h); nc: one past the highest
// nonzero coefficient (6 for the kernels of lib/kernels: degree 5).
// NC >= 0 fixes nc at compile time (the recursion unrolls; segmentPrimitive dispatches).
template <int NC>
SPH_HOST_DEVICE inline Real segmentPrimitiveN(const Real* c, int ncRt, Real d, Real t) {
    const int nc = NC >= 0 ? NC : ncRt;
    constexpr Real inv[kMaxCoef + 1] = {1, 1, 1.0 / 2, 1.0 / 3, 1.0 / 4, 1.0 / 5, 1.0 / 6,
                                        1.0 / 7, 1.0 / 8, 1.0 / 9, 1.0 / 10, 1.0 / 11, 1.0 / 12};
    const Real d2 = d * d, r2 = d2 + t * t, r = std::sqrt(r2);
    Real even = t;                                     // I_0
    Real odd = Real(0.5) * (t * r + (d > 0 ? d2 * std::asinh(t / d) : 0));   // I_1
    Real rOdd = r, rEven = 1;                          // r^k for the current odd / even k
    Real s = c[0] * even + (nc > 1 ? c[1] * odd : 0);
    for (int k = 2; k < nc; ++k) {
        if (k % 2 == 0) {
            rEven *= r2;
            even = (t * rEven + k * d2 * even) * inv[k + 1];
            s += c[k] * even;
        } else {
            rOdd *= r2;
            odd = (t * rOdd + k * d2 * odd) * inv[k + 1];
            s += c[k] * odd;
        }
    }
    return s;
}

// nc 6 (Wendland C2, the quintic spline: degree 5) and 4 (the cubic spline) unrolled.
SPH_HOST_DEVICE inline Real segmentPrimitive(const Real* c, int nc, Real d, Real t) {
    if (nc == 6) return segmentPrimitiveN<6>(c, nc, d, t);
    if (nc == 4) return segmentPrimitiveN<4>(c, nc, d, t);
    return segmentPrimitiveN<-1>(c, nc, d, t);
}

// One past the highest nonzero coefficient of M(r)/q^2 over the kernel's pieces, m_(j+2) for
// j >= 0 (M's q^0 and q^1 terms, nonzero on the later pieces of the splines, are taken apart).
inline int defectCoefficientCount(const IntegralKernel<2>& K) {
    int nc = 1;
    for (int p = 0; p < K.nPieces; ++p)
        for (int j = 2; j < kMaxCoef; ++j)
            if (K.m[p][j] != 0 && j - 1 > nc) nc = j - 1;
    return nc;
}

// One past the highest nonzero coefficient of W over the kernel's pieces.
inline int kernelCoefficientCount(const IntegralKernel<2>& K) {
    int nc = 1;
    for (int p = 0; p < K.nPieces; ++p)
        for (int j = 0; j < kMaxCoef; ++j)
            if (K.w[p][j] != 0 && j + 1 > nc) nc = j + 1;
    return nc;
}

} // namespace integral

// nc: integral::kernelCoefficientCount(K) (computed once per kernel).
SPH_HOST_DEVICE inline Real wIntegralSegmentClosed(const IntegralKernel<2>& K, int nc, const Vec2& x, const Vec2& a,
                                                   const Vec2& b, const Vec2& n) {
    const integral::SegmentFrame f = integral::segmentFrame(x, a, b, n);
    Real ad, t1, t2;
    if (!integral::clipToSupport(f, K.R, ad, t1, t2)) return 0;
    Real breaks[2 * integral::kMaxPieces + 1];
    int nb = 0;
    integral::addBreak(breaks, nb, 0, t1, t2);
    for (int k = 1; k < K.nPieces; ++k) {
        const Real rk = K.knot[k] * K.h;
        if (rk <= ad) continue;
        const Real tk = std::sqrt(rk * rk - f.d * f.d);
        integral::addBreak(breaks, nb, tk, t1, t2);
        integral::addBreak(breaks, nb, -tk, t1, t2);
    }
    const Real dq = ad * K.invH;
    Real sum = 0, lo = t1;
    for (int i = 0; i <= nb; ++i) {
        const Real hi = i < nb ? breaks[i] : t2;
        const Real tm = Real(0.5) * (lo + hi);
        const int piece = K.piece(std::sqrt(f.d * f.d + tm * tm) * K.invH);
        const Real* c = K.w[piece];
        sum += integral::segmentPrimitive(c, nc, dq, hi * K.invH) - integral::segmentPrimitive(c, nc, dq, lo * K.invH);
        lo = hi;
    }
    return sum * K.h;
}

// The same integral as a difference of one function of the end points: along the line of the
// segment (unit direction t, foot of x at t = 0, distance |d|),
//   F(t) = int_0^t W(sqrt(d^2 + s^2)) ds   with t clipped to the support [-T, T], T^2 = R^2 - d^2,
// taken piece by piece from 0 (F is odd), so int_s W dS = F(t_b) - F(t_a). Collinear
// neighbouring segments share an end point and so its F: the solver's boundary pass computes
// it once per particle (boundary/IntegralBoundary.cpp). ad = |d| < R, T as above.
SPH_HOST_DEVICE inline Real segmentCumulative(const IntegralKernel<2>& K, int nc, Real ad, Real T, Real t) {
    const Real tc = t < -T ? -T : (t > T ? T : t);
    const Real ta = std::fabs(tc);
    const Real dq = ad * K.invH, d2 = ad * ad;
    Real sum = 0, lo = 0;
    for (int k = 1; k < K.nPieces; ++k) {
        const Real rk = K.knot[k] * K.h;
        if (rk <= ad) continue;
        const Real tk = std::sqrt(rk * rk - d2);
        if (tk >= ta) break;
        const Real tm = Real(0.5) * (lo + tk);
        const Real* c = K.w[K.piece(std::sqrt(d2 + tm * tm) * K.invH)];
        sum += integral::segmentPrimitive(c, nc, dq, tk * K.invH) - integral::segmentPrimitive(c, nc, dq, lo * K.invH);
        lo = tk;
    }
    const Real tm = Real(0.5) * (lo + ta);
    // the last piece reached (one-piece kernels: piece 0, without the square root)
    const Real* c = K.w[K.nPieces > 1 ? K.piece(std::sqrt(d2 + tm * tm) * K.invH) : 0];
    sum += integral::segmentPrimitive(c, nc, dq, ta * K.invH) - (lo > 0 ? integral::segmentPrimitive(c, nc, dq, lo * K.invH) : 0);
    return (tc < 0 ? -sum : sum) * K.h;
}

SPH_HOST_DEVICE inline Real wIntegralSegmentByEnds(const IntegralKernel<2>& K, int nc, const Vec2& x, const Vec2& a,
                                                   const Vec2& b, const Vec2& n) {
    const Real ad = std::fabs(dot(x - a, n));
    if (ad >= K.R) return 0;
    const Real T = std::sqrt(K.R * K.R - ad * ad);
    const Vec2 t{-n[1], n[0]};   // unit direction a -> b (n is its right-hand normal)
    return segmentCumulative(K, nc, ad, T, dot(b - x, t)) - segmentCumulative(K, nc, ad, T, dot(a - x, t));
}

// c_s of eq. I-5 in closed form: the value of gammaDefectSegment (IntegralGamma.h) without its
// adaptive quadrature of int M(r)/r^2 dt (the exact gamma of the boundary pass's anchor
// evaluations, 6 % of a 2-D INTEGRAL run with the quadrature: docs/performance.md, "Fifth
// session: INTEGRAL cost"). With M = sum_j m_j q^j on a piece and, in units of h (t, d -> t/h, d/h),
//   |d| int M(r)/r^2 dt = m_0 atan(t/d) + d m_1 I_-1 + d sum_(j>=2) m_j I_(j-2)
// (I_k of segmentPrimitive, I_-1 = asinh(t/d)), between the knots' break points;
//   c_s = sign(d)/(2 pi) [(theta2 - theta1) - that],  theta = atan(t/|d|).
// ncM: integral::defectCoefficientCount(K) (computed once per kernel).
SPH_HOST_DEVICE inline Real gammaDefectSegmentClosed(const IntegralKernel<2>& K, int ncM, const Vec2& x,
                                                     const Vec2& a, const Vec2& b, const Vec2& n) {
    const integral::SegmentFrame f = integral::segmentFrame(x, a, b, n);
    Real ad, t1, t2;
    if (!integral::clipToSupport(f, K.R, ad, t1, t2)) return 0;
    const Real angle = std::atan2(t2, ad) - std::atan2(t1, ad);
    Real rest = 0;
    if (ad > 0) {
        Real breaks[2 * integral::kMaxPieces];
        int nb = 0;
        for (int k = 1; k < K.nPieces; ++k) {
            const Real rk = K.knot[k] * K.h;
            if (rk <= ad) continue;
            const Real tk = std::sqrt(rk * rk - f.d * f.d);
            integral::addBreak(breaks, nb, tk, t1, t2);
            integral::addBreak(breaks, nb, -tk, t1, t2);
        }
        const Real dq = ad * K.invH, d2 = f.d * f.d;
        Real lo = t1;
        for (int i = 0; i <= nb; ++i) {
            const Real hi = i < nb ? breaks[i] : t2;
            int piece = 0;
            if (K.nPieces > 1) {
                // r at a point strictly inside the interval's range of r: with the foot inside
                // (lo < 0 < hi) the midpoint could be the foot, where r = |d| may sit on a knot
                const Real tm = lo < 0 && hi > 0 ? Real(0.5) * (-lo > hi ? -lo : hi) : Real(0.5) * (lo + hi);
                piece = K.piece(std::sqrt(d2 + tm * tm) * K.invH);
            }
            const Real* m = K.m[piece];
            const Real tl = lo * K.invH, th = hi * K.invH;
            Real part = dq * (integral::segmentPrimitive(m + 2, ncM, dq, th) - integral::segmentPrimitive(m + 2, ncM, dq, tl));
            if (m[0] != 0) part += m[0] * (std::atan2(th, dq) - std::atan2(tl, dq));
            if (m[1] != 0) part += dq * m[1] * (std::asinh(th / dq) - std::asinh(tl / dq));
            rest += part;
            lo = hi;
        }
    }
    return integral::onFluidSide(f.d, K.R) * (angle - rest) / (2 * std::numbers::pi);
}

} // namespace sph
