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

namespace sph {

namespace integral {

// sum_j c_j I_j(t) for one kernel piece (d, t in units of h).
SPH_HOST_DEVICE inline Real segmentPrimitive(const Real* c, Real d, Real t) {
    const Real d2 = d * d, r = std::sqrt(d2 + t * t);
    Real even = t;                                     // I_0
    Real odd = Real(0.5) * (t * r + (d > 0 ? d2 * std::asinh(t / d) : 0));   // I_1
    Real rk = r;                                       // r^k for the current odd k
    Real rEven = 1;                                    // r^k for the current even k
    Real s = c[0] * even + c[1] * odd;
    for (int k = 2; k < kMaxCoef; ++k) {
        if (k % 2 == 0) {
            rEven *= r * r;
            even = (t * rEven + k * d2 * even) / (k + 1);
            s += c[k] * even;
        } else {
            rk *= r * r;
            odd = (t * rk + k * d2 * odd) / (k + 1);
            s += c[k] * odd;
        }
    }
    return s;
}

} // namespace integral

SPH_HOST_DEVICE inline Real wIntegralSegmentClosed(const IntegralKernel<2>& K, const Vec2& x, const Vec2& a,
                                                   const Vec2& b, const Vec2& n) {
    const integral::SegmentFrame f = integral::segmentFrame(x, a, b, n);
    const Real ad = std::fabs(f.d);
    if (ad >= K.R) return 0;
    const Real T = std::sqrt(K.R * K.R - f.d * f.d);
    const Real t1 = f.ta > -T ? f.ta : -T, t2 = f.tb < T ? f.tb : T;
    if (!(t2 > t1)) return 0;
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
        sum += integral::segmentPrimitive(c, dq, hi * K.invH) - integral::segmentPrimitive(c, dq, lo * K.invH);
        lo = hi;
    }
    return sum * K.h;
}

} // namespace sph
