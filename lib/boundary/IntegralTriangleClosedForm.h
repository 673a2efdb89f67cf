#pragma once
// The 3-D per-triangle integrals of the INTEGRAL wall condition in closed form, for the
// solver's boundary pass (boundary/IntegralBoundary.h): the same values as wIntegralTriangle
// (eq. I-8) and gammaDefectTriangle (eq. I-4) of IntegralGamma.h, which integrate the angle
// numerically (adaptive Gauss-Kronrod to 1e-13), at a fraction of their cost (the angular
// quadrature took 85 % of a 3-D INTEGRAL run: docs/performance.md, "INTEGRAL against DBC").
//
// As in IntegralGamma.h, the triangle is split at the foot p of x (height d) into one wedge
// per edge; in a wedge, at distance e from p to the edge line, the polar angle phi and the
// coordinate t along the edge (from the perpendicular) are tied by t = e tan(phi), so
//   dphi = e dt / (e^2 + t^2),   r^2 = d^2 + rho^2 = a^2 + t^2   (a^2 = d^2 + e^2),
// and on each piece of the kernel the radial functions are polynomials in q = r/h (P, and Q
// up to a 1/q term: IntegralKernel.h). Everything reduces to the wedge moments (units of h)
//   J_n(t) = int q^n dphi = int q^n e / (e^2 + t^2) dt:
//   J_0 = atan(t/e),   d J_-1 = atan(d t / (e q)),
//   J_n = e I_(n-2) + d^2 J_(n-2)               (q^2 = (e^2 + t^2) + d^2)
// with I_k = int q^k dt of the 2-D closed form (IntegralSegmentClosedForm.h, a^2 for d^2):
//   I_-1 = asinh(t/a),  I_0 = t,  I_k = (t q^k + k a^2 I_(k-2)) / (k + 1).
// (d J_-1 by differentiation: d/dt atan(d t/(e q)) = d e / (q (e^2 + t^2)).) Then per wedge
//   int_s W dS part:  sum_j p_j [J_j] - P(d) [J_0]
//   c_s part:         [J_0] - [d J_-1] - |d| (qOff - Q(d)) [J_0] - d (-qm0 [J_-1] + sum_j qc_j [J_(j+1)])
// between the clipped end points and the knots' break points (the solid-angle term [J_0] -
// [d J_-1] is the asin form of IntegralGamma.h rewritten); outside the support (r_c = R) the
// integrand is constant, as there. Checked against the quadrature versions in
// tests/boundary/IntegralTriangleClosedFormTest.cpp.

#include "boundary/IntegralGamma.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sph {

namespace integral {

// One past the highest nonzero coefficient of the piecewise polynomial c over the pieces.
inline int polynomialCount(const Real (*c)[kMaxCoef], int nPieces) {
    int nc = 1;
    for (int p = 0; p < nPieces; ++p)
        for (int j = 0; j < kMaxCoef; ++j)
            if (c[p][j] != 0 && j + 1 > nc) nc = j + 1;
    return nc;
}

// Coefficient counts of a kernel's P (J_0..J_(nP-1)) and Q (J_1..J_nQ), computed once.
struct TriangleCounts {
    int nP = 1, nQ = 1;
};

inline TriangleCounts triangleCounts(const IntegralKernel<3>& K) {
    // Q's ln q term (IntegralKernel.h) is zero for every kernel (M has no linear term: M ~ q^3
    // at 0 and a constant offset on later pieces); its wedge integral has no elementary form.
    for (int k = 0; k < K.nPieces; ++k)
        if (K.qm1[k] != 0) throw std::logic_error("triangleCounts: kernel with a ln q term in Q");
    return {polynomialCount(K.p, K.nPieces), polynomialCount(K.qc, K.nPieces)};
}

// The wedge moments between t1 and t2 (units of h, e > 0, d >= 0): dJ[n] = J_n(t2) - J_n(t1)
// for n = 0..nMax and ddJm1 = d (J_-1(t2) - J_-1(t1)). J_n is linear in the three
// transcendental functions, J_n = A_n(t) + alpha_n J_0 + beta_n d J_-1 + gamma_n I_-1 with
// t-independent alpha, beta, gamma (alpha_n = d^n for even n, beta_n = d^n and
// gamma_n = e g_(n-2) + d^2 gamma_(n-2), g_k = k a^2 g_(k-2)/(k+1), g_-1 = 1, for odd n), so the
// transcendental differences are taken once per interval with the difference formulas
//   atan(x2) - atan(x1) = atan2(x2 - x1, 1 + x1 x2)            (increasing: result in [0, pi))
//   asinh(t2/a) - asinh(t1/a) = asinh((t2 q1 - t1 q2) / a^2)
//                             = asinh((t2 - t1)(t2 + t1) / (t2 q1 + t1 q2))   (t1 t2 > 0)
// (the form without cancellation for each sign), 3 calls per interval instead of 6.
SPH_HOST_DEVICE inline void wedgeMomentDifferences(Real e, Real d, Real t1, Real t2, int nMax, Real* dJ,
                                                   Real& ddJm1) {
    constexpr Real inv[kMaxCoef + 2] = {1, 1, 1.0 / 2, 1.0 / 3, 1.0 / 4, 1.0 / 5, 1.0 / 6, 1.0 / 7,
                                        1.0 / 8, 1.0 / 9, 1.0 / 10, 1.0 / 11, 1.0 / 12, 1.0 / 13};
    const Real d2 = d * d, a2 = d2 + e * e;
    const Real q1 = std::sqrt(a2 + t1 * t1), q2 = std::sqrt(a2 + t2 * t2);
    const Real dJ0 = std::atan2(e * (t2 - t1), e * e + t1 * t2);
    Real dJm1 = 0;
    if (d > 0) {
        const Real u1 = d * t1 / (e * q1), u2 = d * t2 / (e * q2);
        dJm1 = std::atan2(u2 - u1, 1 + u1 * u2);
    }
    ddJm1 = dJm1;
    dJ[0] = dJ0;
    if (nMax < 1) return;
    const Real dIm1 = t1 * t2 > 0 ? std::asinh((t2 - t1) * (t2 + t1) / (t2 * q1 + t1 * q2))
                                  : std::asinh((t2 * q1 - t1 * q2) / a2);
    // Algebraic parts A_n at both ends (the recursion with the transcendental terms set to 0)
    // and the coefficients gamma (of I_-1) and d^n, run together.
    Real IoddA1 = 0, IoddA2 = 0, IevenA1 = t1, IevenA2 = t2;   // I_k's algebraic parts
    Real qOdd1 = q1, qOdd2 = q2, qEven1 = 1, qEven2 = 1;
    Real gOdd = 1;                      // g_k: coefficient of I_-1 in I_k (odd k)
    Real gam[kMaxCoef + 2];             // gamma_n (odd n)
    Real dn[kMaxCoef + 2];              // d^n
    dn[0] = 1;
    dn[1] = d;
    gam[1] = e;
    dJ[1] = e * gOdd * dIm1 + d * dJm1;   // J_1 = e I_-1 + d (d J_-1): A_1 = 0
    Real A[kMaxCoef + 2];
    A[0] = 0;
    A[1] = 0;
    for (int n = 2; n <= nMax; ++n) {
        const int k = n - 2;   // J_n = e I_k + d^2 J_(n-2)
        dn[n] = dn[n - 2] * d2;
        if (k % 2 == 1) {
            IoddA1 = (t1 * qOdd1 + k * a2 * IoddA1) * inv[k + 1];
            IoddA2 = (t2 * qOdd2 + k * a2 * IoddA2) * inv[k + 1];
            gOdd = k * a2 * gOdd * inv[k + 1];
            qOdd1 *= q1 * q1;
            qOdd2 *= q2 * q2;
        } else if (k >= 2) {
            qEven1 *= q1 * q1;
            qEven2 *= q2 * q2;
            IevenA1 = (t1 * qEven1 + k * a2 * IevenA1) * inv[k + 1];
            IevenA2 = (t2 * qEven2 + k * a2 * IevenA2) * inv[k + 1];
        }
        A[n] = e * (k % 2 == 1 ? IoddA2 - IoddA1 : IevenA2 - IevenA1) + d2 * A[n - 2];
        if (n % 2 == 0) {
            dJ[n] = A[n] + dn[n] * dJ0;
        } else {
            gam[n] = e * gOdd + d2 * gam[n - 2];
            dJ[n] = A[n] + dn[n - 1] * d * dJm1 + gam[n] * dIm1;
        }
    }
}

// The frame of edge a -> b seen from the foot p: perpendicular distance e, tangential
// coordinates sa < sb of the end points, orientation (+1 counter-clockwise about n); the same
// quantities and degeneracy test as edgeWedge (IntegralGamma.h), without its angles.
struct EdgeLine {
    Real e, sa, sb, sign;
    bool degenerate;
};

SPH_HOST_DEVICE inline EdgeLine edgeLine(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& n) {
    const Vec3 ap = a - p, bp = b - p;
    Vec3 t = b - a;
    const Real L = norm(t);
    t *= Real(1) / L;
    const Real e = norm(cross(norm2(ap) < norm2(bp) ? ap : bp, t));
    const Real orient = dot(n, cross(ap, bp));
    EdgeLine w{e, dot(ap, t), dot(bp, t), orient >= 0 ? Real(1) : Real(-1), false};
    if (!(e > Real(1e-14) * (L + norm(ap)))) w.degenerate = true;
    return w;
}

} // namespace integral

// What the edges of one triangle share, seen from x: the height d of x over the plane, the
// foot p and the kernel values at |d| (TriangleView), and the contribution of one edge a -> b
// (signed: the triangle's integral is the sum over its three edges). A coplanar neighbour
// traverses a shared edge the other way and gets minus this value, to round-off: the solver's
// boundary pass reuses it (boundary/IntegralBoundary.cpp).
struct TriangleView {
    Real d, ad, dq, rhoR2, Pd, pInf, Qd, phiInf;
    Vec3 p;
    int nMax;
    bool wantDefect, inReach;
};

SPH_HOST_DEVICE inline TriangleView triangleView(const IntegralKernel<3>& K, integral::TriangleCounts cnt,
                                                 const Vec3& x, const Vec3& a, const Vec3& n, bool wantDefect) {
    TriangleView f{};
    f.d = dot(x - a, n);
    f.ad = std::fabs(f.d);
    f.inReach = f.ad < K.R;
    if (!f.inReach) return f;
    f.p = x - n * f.d;
    f.rhoR2 = K.R * K.R - f.d * f.d;
    f.Pd = K.P(f.ad);
    f.pInf = K.P(K.R) - f.Pd;
    f.wantDefect = wantDefect;
    f.Qd = wantDefect ? K.Q(f.ad) : 0;
    f.phiInf = wantDefect ? 1 - f.ad / K.R - f.ad * (K.Q(K.R) - f.Qd) : 0;
    f.dq = f.ad * K.invH;
    f.nMax = wantDefect ? (cnt.nQ > cnt.nP - 1 ? cnt.nQ : cnt.nP - 1) : cnt.nP - 1;
    return f;
}

// c_s from the sum of its edges' pc.
SPH_HOST_DEVICE inline Real triangleDefect(const IntegralKernel<3>& K, const TriangleView& f, Real sumPc) {
    return integral::onFluidSide(f.d, K.R) * sumPc / (4 * std::numbers::pi);
}

// Edge a -> b of a triangle with unit normal n seen through f (f.inReach): its signed part of
// int_s W dS (pw) and, when f.wantDefect, of 4 pi c_s / sign(d) (pc).
SPH_HOST_DEVICE inline void edgeIntegralsClosed(const IntegralKernel<3>& K, integral::TriangleCounts cnt,
                                                const TriangleView& f, const Vec3& a, const Vec3& b, const Vec3& n,
                                                Real& pw, Real& pc) {
    using namespace integral;
    pw = 0;
    pc = 0;
    const EdgeLine w = edgeLine(f.p, a, b, n);
    if (w.degenerate) return;
    const Real e2 = w.e * w.e;
    // Angle of [t1, t2] seen from the foot: atan(t2/e) - atan(t1/e), t1 < t2.
    auto angle = [&](Real t1, Real t2) { return std::atan2(w.e * (t2 - t1), e2 + t1 * t2); };
    Real lo = w.sa, hi = w.sa;   // the part of the edge within the support (empty: lo = hi)
    if (e2 < f.rhoR2) {
        const Real tR = std::sqrt(f.rhoR2 - e2);
        lo = w.sa > -tR ? w.sa : -tR;
        hi = w.sb < tR ? w.sb : tR;
        if (!(hi > lo)) lo = hi = w.sa;
    }
    Real outside;   // angle of the edge beyond the support (r_c = R there)
    if (!(hi > lo)) {
        outside = angle(w.sa, w.sb);
    } else {
        outside = (lo > w.sa ? angle(w.sa, lo) : 0) + (w.sb > hi ? angle(hi, w.sb) : 0);
        // Break points where r crosses a knot: t_k = sqrt(r_k^2 - a^2).
        Real brk[2 * kMaxPieces];
        int nb = 0;
        const Real a2q = (f.d * f.d + e2) * K.invH * K.invH;
        for (int k = 1; k < K.nPieces; ++k) {
            const Real s2 = K.knot[k] * K.knot[k] - a2q;
            if (s2 <= 0) continue;
            const Real tk = std::sqrt(s2) * K.h;
            addBreak(brk, nb, -tk, lo, hi);
            addBreak(brk, nb, tk, lo, hi);
        }
        const Real eq = w.e * K.invH;
        Real inner = 0, innerC = 0, tStart = lo;
        for (int s = 0; s <= nb; ++s) {   // kernel pieces between lo, the breaks and hi
            const Real tEnd = s < nb ? brk[s] : hi;
            Real dJ[kMaxCoef + 2], ddJm1;
            wedgeMomentDifferences(eq, f.dq, tStart * K.invH, tEnd * K.invH, f.nMax, dJ, ddJm1);
            const Real tm = Real(0.5) * (tStart + tEnd) * K.invH;
            const int k = K.piece(std::sqrt(a2q + tm * tm));
            Real sp = 0;
            for (int j = 0; j < cnt.nP; ++j) sp += K.p[k][j] * dJ[j];
            inner += sp - f.Pd * dJ[0];
            if (f.wantDefect) {
                Real sq = 0;
                for (int j = 0; j < cnt.nQ; ++j) sq += K.qc[k][j] * dJ[j + 1];
                // solid angle (dJ_0 - d dJ_-1) minus |d| int (Q - Q(d)) dphi
                innerC += dJ[0] - ddJm1 - (f.ad * (K.qOff[k] - f.Qd) * dJ[0] + f.dq * sq - K.qm0[k] * ddJm1);
            }
            tStart = tEnd;
        }
        pw = inner;
        pc = innerC;
    }
    pw = w.sign * (pw + f.pInf * outside);
    pc = f.wantDefect ? w.sign * (pc + f.phiInf * outside) : 0;
}

// int_s W dS (eq. I-8) and, when wantDefect, c_s (eq. I-4) of the triangle a, b, c with unit
// normal n (into the fluid), in closed form. cnt: integral::triangleCounts(K).
SPH_HOST_DEVICE inline void triangleIntegralsClosed(const IntegralKernel<3>& K, integral::TriangleCounts cnt,
                                                    const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c,
                                                    const Vec3& n, bool wantDefect, Real& wInt, Real& defect) {
    wInt = 0;
    defect = 0;
    const TriangleView f = triangleView(K, cnt, x, a, n, wantDefect);
    if (!f.inReach) return;
    const Vec3 v[3] = {a, b, c};
    Real sumC = 0;
    for (int i = 0; i < 3; ++i) {
        Real pw, pc;
        edgeIntegralsClosed(K, cnt, f, v[i], v[(i + 1) % 3], n, pw, pc);
        wInt += pw;
        sumC += pc;
    }
    if (wantDefect) defect = triangleDefect(K, f, sumC);
}

SPH_HOST_DEVICE inline Real wIntegralTriangleClosed(const IntegralKernel<3>& K, integral::TriangleCounts cnt,
                                                    const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c,
                                                    const Vec3& n) {
    Real w, defect;
    triangleIntegralsClosed(K, cnt, x, a, b, c, n, false, w, defect);
    return w;
}

SPH_HOST_DEVICE inline Real gammaDefectTriangleClosed(const IntegralKernel<3>& K, integral::TriangleCounts cnt,
                                                      const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c,
                                                      const Vec3& n) {
    Real w, defect;
    triangleIntegralsClosed(K, cnt, x, a, b, c, n, true, w, defect);
    return defect;
}

} // namespace sph
