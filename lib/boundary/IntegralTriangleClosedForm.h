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
// integrand is constant, as there (taken once per triangle, from the angle it subtends about the
// foot: triangleAngle below). Checked against the quadrature versions in
// tests/boundary/IntegralTriangleClosedFormTest.cpp.

#include "boundary/IntegralMath.h"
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
//   atan(x2) - atan(x1) = atan2(x2 - x1, 1 + x1 x2)            (increasing: result in [0, pi);
//                                                              atan2Upper, IntegralMath.h)
//   asinh(t2/a) - asinh(t1/a) = asinh((t2 q1 - t1 q2) / a^2)
//                             = asinh((t2 - t1)(t2 + t1) / (t2 q1 + t1 q2))   (t1 t2 > 0)
// (the form without cancellation for each sign), 3 calls per interval instead of 6.
// NMax >= 0 fixes nMax at compile time (the recursion then unrolls: the kernels of lib/kernels
// need nMax 5 or 7, see edgeIntegralsClosed); -1 takes nMaxRt.
template <int NMax>
SPH_HOST_DEVICE inline void wedgeMomentDifferencesN(Real e, Real d, Real t1, Real t2, int nMaxRt, Real* dJ,
                                                    Real& ddJm1) {
    const int nMax = NMax >= 0 ? NMax : nMaxRt;
    constexpr Real inv[kMaxCoef + 2] = {1, 1, 1.0 / 2, 1.0 / 3, 1.0 / 4, 1.0 / 5, 1.0 / 6, 1.0 / 7,
                                        1.0 / 8, 1.0 / 9, 1.0 / 10, 1.0 / 11, 1.0 / 12, 1.0 / 13};
    const Real d2 = d * d, a2 = d2 + e * e;
    const Real q1 = std::sqrt(a2 + t1 * t1), q2 = std::sqrt(a2 + t2 * t2);
    const Real dJ0 = atan2Upper(e * (t2 - t1), e * e + t1 * t2);
    Real dJm1 = 0;
    if (d > 0) {
        const Real u1 = d * t1 / (e * q1), u2 = d * t2 / (e * q2);
        dJm1 = atan2Upper(u2 - u1, 1 + u1 * u2);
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

SPH_HOST_DEVICE inline void wedgeMomentDifferences(Real e, Real d, Real t1, Real t2, int nMax, Real* dJ,
                                                   Real& ddJm1) {
    wedgeMomentDifferencesN<-1>(e, d, t1, t2, nMax, dJ, ddJm1);
}

// The fixed frame of edge a -> b of a triangle with unit normal n: unit tangent t = (b - a) / |b - a|
// and in-plane normal m = t x n (out of the triangle when it is counter-clockwise about n). The
// elements do not move: the solver's boundary pass computes the frames once.
struct EdgeFrame {
    Vec3 t, m;
};

SPH_HOST_DEVICE inline EdgeFrame edgeFrame(const Vec3& a, const Vec3& b, const Vec3& n) {
    Vec3 t = b - a;
    t *= Real(1) / norm(t);
    return {t, cross(t, n)};
}

// Edge a -> b seen from x, with its frame F and an anchor point o on its line: the signed
// distance s = (o - x).m from the foot p of x to the edge line, e = |s|, the orientation
// sign(s) of the sub-triangle (p, a, b) (n.((a - p) x (b - p)) = |b - a| (a - p).m, and
// (a - p).m = (o - x).m: m is parallel to the plane and o - a to t), and the coordinates
// sa = (a - x).t < sb = (b - x).t of the end points from the foot. The same quantities as
// edgeWedge (IntegralGamma.h) from dot products with the fixed frame, without its angles, square
// roots and divisions; degenerate (the foot on the edge line to 1e-14 relative, a sub-triangle
// of no area) as there, with a scale symmetric in a and b. A coplanar neighbour that traverses
// the edge as b -> a with the frame (-t, -m) and the same anchor gets s, sa, sb exactly negated
// (sa, sb swapped): its sign is the opposite and its degeneracy the same, bit for bit.
// A degenerate edge gets e = 0 (no flag: a bool member made the compiler assemble the struct
// through a byte store and a wider load, a store-forwarding stall that took 16 % of a 3-D run).
struct EdgeLine {
    Real e, sa, sb, sign;
    SPH_HOST_DEVICE bool degenerate() const { return !(e > 0); }
};

SPH_HOST_DEVICE inline EdgeLine edgeLine(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& o,
                                         const EdgeFrame& F) {
    const Real s = dot(o - x, F.m);
    const Real sa = dot(a - x, F.t), sb = dot(b - x, F.t);
    const Real e = std::fabs(s);
    const bool degenerate = !(e > Real(1e-14) * ((sb - sa) + (std::fabs(sa) + std::fabs(sb))));
    return EdgeLine{degenerate ? Real(0) : e, sa, sb, s >= 0 ? Real(1) : Real(-1)};
}

} // namespace integral

// What the edges of one triangle share, seen from x: the height d of x over the plane and the
// kernel values at |d| (TriangleView), and the contribution of one edge a -> b (signed: the
// triangle's integral is the sum over its three edges plus the part beyond the support,
// triangleAngle below). A coplanar neighbour traverses a shared edge the other way and gets minus
// this value, to round-off: the solver's boundary pass reuses it (boundary/IntegralBoundary.cpp).
struct TriangleView {
    Real d, ad, dq, rhoR2, Pd, PR, pInf, Qd, phiInf;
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
    f.rhoR2 = K.R * K.R - f.d * f.d;
    f.Pd = K.P(f.ad);
    f.PR = K.PofR;
    f.pInf = f.PR - f.Pd;
    f.wantDefect = wantDefect;
    f.Qd = wantDefect ? K.Q(f.ad) : 0;
    f.phiInf = wantDefect ? 1 - f.ad / K.R - f.ad * (K.QofR - f.Qd) : 0;
    f.dq = f.ad * K.invH;
    f.nMax = wantDefect ? (cnt.nQ > cnt.nP - 1 ? cnt.nQ : cnt.nP - 1) : cnt.nP - 1;
    return f;
}

// c_s from the sum of its edges' pc.
SPH_HOST_DEVICE inline Real triangleDefect(const IntegralKernel<3>& K, const TriangleView& f, Real sumPc) {
    return integral::onFluidSide(f.d, K.R) * sumPc / (4 * std::numbers::pi);
}

// Edge a -> b of a triangle seen through f (f.inReach) and w = edgeLine(x, a, b, ...): its signed
// part of int_s W dS (pw) and, when f.wantDefect, of 4 pi c_s / sign(d) (pc), from the part of its
// wedge where the edge is within the support only. Beyond the support (r_c = R) the wedge
// integrands are the constants pInf = P(R) - P(|d|) and phiInf, so an edge's share there is that
// constant times the angle of its outer parts, outer = total - inner; summed over the triangle's
// edges the total angles give the angle Theta the triangle subtends about the foot
// (triangleAngle), so the edge keeps -constant x (inner angle) and the triangle adds
// constant x Theta once:
//   pw = sign (sum_pieces [sum_j p_j dJ_j - P(|d|) dJ_0] - pInf [J_0]) = sign sum_pieces [sum_j p_j dJ_j - P(R) dJ_0]
// An edge outside the support then costs no transcendental function at all (it did one atan2
// per outer part before: docs/performance.md, "Fifth session: INTEGRAL cost").
// NP, NQ >= 0 fix cnt at compile time (edgeIntegralsClosed below dispatches); -1: cnt.
template <int NP, int NQ>
SPH_HOST_DEVICE inline void edgeIntegralsClosedN(const IntegralKernel<3>& K, integral::TriangleCounts cnt,
                                                 const TriangleView& f, const integral::EdgeLine& w, Real& pw,
                                                 Real& pc) {
    using namespace integral;
    const int nP = NP >= 0 ? NP : cnt.nP, nQ = NQ >= 0 ? NQ : cnt.nQ;
    // the recursion's length, f.nMax: nP - 1, or max(nQ, nP - 1) with the defect
    constexpr int NMax = NP >= 0 && NQ >= 0 && NQ <= NP - 1 ? NP - 1 : -1;
    pw = 0;
    pc = 0;
    if (w.degenerate()) return;
    const Real e2 = w.e * w.e;
    if (!(e2 < f.rhoR2)) return;   // the edge's line misses the support
    const Real tR = std::sqrt(f.rhoR2 - e2);
    const Real lo = w.sa > -tR ? w.sa : -tR;   // the part of the edge within the support
    const Real hi = w.sb < tR ? w.sb : tR;
    if (!(hi > lo)) return;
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
        wedgeMomentDifferencesN<NMax>(eq, f.dq, tStart * K.invH, tEnd * K.invH, f.nMax, dJ, ddJm1);
        int k = 0;   // the kernel's piece on the interval (one-piece kernels: no square root)
        if (K.nPieces > 1) {
            const Real tm = Real(0.5) * (tStart + tEnd) * K.invH;
            k = K.piece(std::sqrt(a2q + tm * tm));
        }
        Real sp = 0;
        for (int j = 0; j < nP; ++j) sp += K.p[k][j] * dJ[j];
        inner += sp - f.PR * dJ[0];
        if (f.wantDefect) {
            Real sq = 0;
            for (int j = 0; j < nQ; ++j) sq += K.qc[k][j] * dJ[j + 1];
            // solid angle (dJ_0 - d dJ_-1) minus |d| int (Q - Q(d)) dphi, minus phiInf dJ_0
            innerC += dJ[0] - ddJm1 - (f.ad * (K.qOff[k] - f.Qd) * dJ[0] + f.dq * sq - K.qm0[k] * ddJm1) -
                      f.phiInf * dJ[0];
        }
        tStart = tEnd;
    }
    pw = w.sign * inner;
    pc = f.wantDefect ? w.sign * innerC : 0;
}

// The counts of the kernels of lib/kernels (P of degree 7, Q to q^7: Wendland C2 and the quintic
// spline; degree 5 and q^5: the cubic spline) with the recursion unrolled; others at run time.
SPH_HOST_DEVICE inline void edgeIntegralsClosed(const IntegralKernel<3>& K, integral::TriangleCounts cnt,
                                                const TriangleView& f, const integral::EdgeLine& w, Real& pw,
                                                Real& pc) {
    if (cnt.nP == 8 && cnt.nQ == 7) edgeIntegralsClosedN<8, 7>(K, cnt, f, w, pw, pc);
    else if (cnt.nP == 6 && cnt.nQ == 5) edgeIntegralsClosedN<6, 5>(K, cnt, f, w, pw, pc);
    else edgeIntegralsClosedN<-1, -1>(K, cnt, f, w, pw, pc);
}

// The angle Theta a triangle subtends about the foot of x, the sum over its edges of sign times
// the edge's angle (degenerate edges: 0), from its three edge lines: when no edge is degenerate
// the foot is strictly inside (all three orientations equal: Theta = 2 pi sign) or strictly
// outside (Theta = 0), exactly, without an atan2; with the foot on an edge line (pi on an edge,
// the corner's angle at a vertex, 0 on an extension) the non-degenerate edges' angles are summed.
SPH_HOST_DEVICE inline Real triangleAngle(const integral::EdgeLine* w) {
    if (!w[0].degenerate() && !w[1].degenerate() && !w[2].degenerate())
        return w[0].sign == w[1].sign && w[1].sign == w[2].sign ? w[0].sign * (2 * std::numbers::pi) : Real(0);
    Real theta = 0;
    for (int k = 0; k < 3; ++k)
        if (!w[k].degenerate())
            theta += w[k].sign * integral::atan2Upper(w[k].e * (w[k].sb - w[k].sa), w[k].e * w[k].e + w[k].sa * w[k].sb);
    return theta;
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
    integral::EdgeLine w[3];
    Real sumC = 0;
    for (int i = 0; i < 3; ++i) {
        const Vec3& p = v[i];
        const Vec3& q = v[(i + 1) % 3];
        w[i] = integral::edgeLine(x, p, q, p, integral::edgeFrame(p, q, n));
        Real pw, pc;
        edgeIntegralsClosed(K, cnt, f, w[i], pw, pc);
        wInt += pw;
        sumC += pc;
    }
    const Real theta = triangleAngle(w);
    wInt += f.pInf * theta;
    if (wantDefect) defect = triangleDefect(K, f, sumC + f.phiInf * theta);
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
