#pragma once
// INTEGRAL (semi-analytical) wall condition, geometric core: the renormalisation factor
//   gamma(x) = int_{fluid} W(|x - y|) dy                                          [eq. I-1]
// and its gradient, computed from the boundary elements of the walls (Ferrand et al. 2013,
// IJNMF 71:446; Mayrhofer et al. 2013, CPC 184:2515), plus the per-element surface terms
// of the gradient and divergence operators. Derivation and equation numbers:
// docs/formulation.md, section "INTEGRAL boundary: renormalisation and surface terms".
//
// With the radial field F(y) = (M(r) - 1) (y - x) / (omega_D r^D), r = |y - x|, which has
// div F = W - delta_x and vanishes for r >= R, the divergence theorem over the fluid gives
//   gamma(x) = 1 - sum_s c_s(x),
//   c_s(x)   = (1/omega_D) int_s (1 - M(r)) (x - y).n_s / r^D dS(y)              [eq. I-4]
// (n_s the unit normal of element s pointing into the fluid): a kernel-weighted solid angle.
// Each element's c_s is evaluated in polar coordinates about the foot of x on its line or
// plane: the pure solid-angle part exactly, the kernel part with exact radial moments
// (boundary/IntegralKernel.h) and an adaptive Gauss rule in the remaining angle.
//   grad gamma(x) = sum_s grad gamma_s,  grad gamma_s = (int_s W(|x - y|) dS) n_s   [eq. I-7]
//
// Valid for x in the fluid (on the fluid side of the walls): at a point exactly on a flat
// wall the value is the limit from the fluid side (0.5); at an edge or corner evaluate it
// just inside (the limit depends on the direction there). The rim of an open face is a
// wall that ends: within R of such a rim, gamma is 1 minus the kernel-weighted solid angle of
// the walls (the free surface is not a wall) and grad gamma = sum_s (int_s W) n_s is no longer
// its exact gradient; everywhere else (a closed wall within the support) it is.
//
// Per-element functions take plain values (SPH_HOST_DEVICE, no std:: containers), so a
// solver pair loop over (particle, nearby element) can call them directly.

#include "boundary/IntegralElements.h"
#include "boundary/IntegralKernel.h"
#include "boundary/IntegralQuadrature.h"
#include "core/Vec.h"

#include <cmath>
#include <numbers>

namespace sph {

namespace integral {

SPH_HOST_DEVICE inline Vec3 cross(const Vec3& a, const Vec3& b) {
    Vec3 c;
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
    return c;
}

// Sorted insertion of a break point strictly inside (lo, hi) into pts[0..n).
SPH_HOST_DEVICE inline void addBreak(Real* pts, int& n, Real v, Real lo, Real hi) {
    if (!(v > lo && v < hi)) return;
    int i = n++;
    while (i > 0 && pts[i - 1] > v) {
        pts[i] = pts[i - 1];
        --i;
    }
    pts[i] = v;
}

// Integral of f over [lo, hi] split at the given break points (where f is not smooth).
template <class F>
SPH_HOST_DEVICE inline Real integratePieces(const F& f, Real lo, Real hi, const Real* breaks,
                                            int nBreaks) {
    Real s = 0, a = lo;
    for (int i = 0; i < nBreaks; ++i) {
        s += integrateAdaptive(f, a, breaks[i]);
        a = breaks[i];
    }
    return s + integrateAdaptive(f, a, hi);
}

// Side of the element x is on: +1 on the fluid side, and on the element's plane itself
// (within round-off, 1e-12 R, of it: a point computed to lie on the wall must not flip to
// the solid side and get gamma = 1.5); -1 behind it.
SPH_HOST_DEVICE inline Real onFluidSide(Real d, Real R) { return d >= -Real(1e-12) * R ? 1 : -1; }

// Local frame of a segment a -> b seen from x: signed distance d (> 0 on the fluid side),
// tangential coordinates ta < tb of the end points relative to the foot of x.
struct SegmentFrame {
    Real d, ta, tb;
};

SPH_HOST_DEVICE inline SegmentFrame segmentFrame(const Vec2& x, const Vec2& a, const Vec2& b,
                                                  const Vec2& n) {
    Vec2 t = b - a;
    t *= Real(1) / norm(t);
    return {dot(x - a, n), dot(a - x, t), dot(b - x, t)};
}

// The part of the segment (frame f) inside the support of radius R about x: ad = |d| and
// [t1, t2] = [ta, tb] clipped to |t| <= sqrt(R^2 - d^2). False when none of it is inside.
SPH_HOST_DEVICE inline bool clipToSupport(const SegmentFrame& f, Real R, Real& ad, Real& t1, Real& t2) {
    ad = std::fabs(f.d);
    if (ad >= R) return false;
    const Real T = std::sqrt(R * R - f.d * f.d);
    t1 = f.ta > -T ? f.ta : -T;
    t2 = f.tb < T ? f.tb : T;
    return t2 > t1;
}

// The sub-triangle (foot p, edge a -> b) of a triangle in 3-D: perpendicular distance e from
// p to the edge line, polar angles phiA < phiB of the end points measured from that
// perpendicular, and the orientation (+1: counter-clockwise about n).
struct EdgeWedge {
    Real e, phiA, phiB, sign;
    bool degenerate;
};

SPH_HOST_DEVICE inline EdgeWedge edgeWedge(const Vec3& p, const Vec3& a, const Vec3& b,
                                           const Vec3& n) {
    const Vec3 ap = a - p, bp = b - p;
    Vec3 t = b - a;
    const Real L = norm(t);
    t *= Real(1) / L;
    const Real sa = dot(ap, t), sb = dot(bp, t);
    // e = |(a - p) x t| = |(b - p) x t|: from the end point nearer to p, whose difference
    // vector is short, so that e keeps its relative accuracy when p is near a vertex.
    const Real e = norm(integral::cross(norm2(ap) < norm2(bp) ? ap : bp, t));
    const Real orient = dot(n, cross(ap, bp));
    EdgeWedge w{e, 0, 0, orient >= 0 ? Real(1) : Real(-1), false};
    // p on the edge line: the sub-triangle has no area (its angle is 0 or its radius is 0).
    if (!(e > Real(1e-14) * (L + norm(ap)))) {
        w.degenerate = true;
        return w;
    }
    w.phiA = std::atan2(sa, e);
    w.phiB = std::atan2(sb, e);
    return w;
}

} // namespace integral

// ---------------------------------------------------------------- 2-D: segments

// c_s of eq. I-4 for the segment a -> b with unit normal n (into the fluid).
// c_s = sign(d)/(2 pi) [ (theta2 - theta1) - |d| int_{t1}^{t2} M(r)/r^2 dt ],  r^2 = d^2 + t^2,
// theta = atan(t/|d|), t clipped to the support |t| <= sqrt(R^2 - d^2)            [eq. I-5]
SPH_HOST_DEVICE inline Real gammaDefectSegment(const IntegralKernel<2>& K, const Vec2& x,
                                               const Vec2& a, const Vec2& b, const Vec2& n) {
    const integral::SegmentFrame f = integral::segmentFrame(x, a, b, n);
    Real ad, t1, t2;
    if (!integral::clipToSupport(f, K.R, ad, t1, t2)) return 0;
    const Real angle = std::atan2(t2, ad) - std::atan2(t1, ad);
    Real rest = 0;
    if (ad > 0) {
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
        const Real d2 = f.d * f.d;
        auto g = [&](Real t) {
            const Real r2 = d2 + t * t;
            return K.M(std::sqrt(r2)) / r2;
        };
        rest = ad * integral::integratePieces(g, t1, t2, breaks, nb);
    }
    return integral::onFluidSide(f.d, K.R) * (angle - rest) / (2 * std::numbers::pi);
}

// int_s W(|x - y|) dS over the segment a -> b                                     [eq. I-8]
SPH_HOST_DEVICE inline Real wIntegralSegment(const IntegralKernel<2>& K, const Vec2& x,
                                             const Vec2& a, const Vec2& b, const Vec2& n) {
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
    const Real d2 = f.d * f.d;
    auto g = [&](Real t) { return K.W(std::sqrt(d2 + t * t)); };
    return integral::integratePieces(g, t1, t2, breaks, nb);
}

// ---------------------------------------------------------------- 3-D: triangles

// c_s of eq. I-4 for the triangle a, b, c with unit normal n (into the fluid). About the foot
// p of x on the plane, each edge spans a wedge of angle phi in which the triangle reaches
// rho_max = e / cos(phi); integrating r first (exact, eq. I-6):
//   c_s = sign(d)/(4 pi) sum_edges sign_e int Phi(phi) dphi,
//   Phi = 1 - |d|/r_c - |d| (Q(r_c) - Q(|d|)),   r_c = min(sqrt(d^2 + rho_max^2), R),
// with the solid-angle part int (1 - |d|/r_c) dphi in closed form:
//   int_0^phi |d| / sqrt(d^2 + e^2/cos^2) = asin(|d| sin(phi) / sqrt(d^2 + e^2)).
SPH_HOST_DEVICE inline Real gammaDefectTriangle(const IntegralKernel<3>& K, const Vec3& x,
                                                const Vec3& a, const Vec3& b, const Vec3& c,
                                                const Vec3& n) {
    const Real d = dot(x - a, n), ad = std::fabs(d);
    if (ad >= K.R) return 0;
    const Vec3 p = x - n * d;
    const Real rhoR2 = K.R * K.R - d * d, rhoR = std::sqrt(rhoR2);
    const Real Qd = K.Q(ad);
    const Real phiInf = 1 - ad / K.R - ad * (K.Q(K.R) - Qd);   // Phi where rho_max >= rho_R
    const Vec3 v[3] = {a, b, c};
    Real sum = 0;
    for (int i = 0; i < 3; ++i) {
        const integral::EdgeWedge w = integral::edgeWedge(p, v[i], v[(i + 1) % 3], n);
        if (w.degenerate) continue;
        Real part;
        if (w.e >= rhoR) {
            part = phiInf * (w.phiB - w.phiA);
        } else {
            const Real phiR = std::acos(w.e / rhoR);
            const Real lo = w.phiA > -phiR ? w.phiA : -phiR, hi = w.phiB < phiR ? w.phiB : phiR;
            part = phiInf * ((w.phiB - w.phiA) - (hi > lo ? hi - lo : 0));
            if (hi > lo) {
                const Real s = ad / std::sqrt(d * d + w.e * w.e);
                const Real solid = (hi - lo) - (std::asin(s * std::sin(hi)) - std::asin(s * std::sin(lo)));
                Real rest = 0;
                if (ad > 0) {
                    Real breaks[2 * integral::kMaxPieces];
                    int nb = 0;
                    for (int k = 1; k < K.nPieces; ++k) {
                        const Real rk = K.knot[k] * K.h;
                        if (rk * rk - d * d <= w.e * w.e) continue;
                        const Real pk = std::acos(w.e / std::sqrt(rk * rk - d * d));
                        integral::addBreak(breaks, nb, pk, lo, hi);
                        integral::addBreak(breaks, nb, -pk, lo, hi);
                    }
                    const Real e2 = w.e * w.e, d2 = d * d;
                    auto g = [&](Real phi) {
                        const Real cs = std::cos(phi);
                        return K.Q(std::sqrt(d2 + e2 / (cs * cs))) - Qd;
                    };
                    rest = ad * integral::integratePieces(g, lo, hi, breaks, nb);
                }
                part += solid - rest;
            }
        }
        sum += w.sign * part;
    }
    return integral::onFluidSide(d, K.R) * sum / (4 * std::numbers::pi);
}

// int_s W(|x - y|) dS over the triangle a, b, c: in the same wedges,
//   int_0^rho_max W(r) rho drho = P(r_c) - P(|d|)                                  [eq. I-8]
SPH_HOST_DEVICE inline Real wIntegralTriangle(const IntegralKernel<3>& K, const Vec3& x,
                                              const Vec3& a, const Vec3& b, const Vec3& c,
                                              const Vec3& n) {
    const Real d = dot(x - a, n), ad = std::fabs(d);
    if (ad >= K.R) return 0;
    const Vec3 p = x - n * d;
    const Real rhoR = std::sqrt(K.R * K.R - d * d);
    const Real Pd = K.P(ad), pInf = K.P(K.R) - Pd;
    const Vec3 v[3] = {a, b, c};
    Real sum = 0;
    for (int i = 0; i < 3; ++i) {
        const integral::EdgeWedge w = integral::edgeWedge(p, v[i], v[(i + 1) % 3], n);
        if (w.degenerate) continue;
        Real part;
        if (w.e >= rhoR) {
            part = pInf * (w.phiB - w.phiA);
        } else {
            const Real phiR = std::acos(w.e / rhoR);
            const Real lo = w.phiA > -phiR ? w.phiA : -phiR, hi = w.phiB < phiR ? w.phiB : phiR;
            part = pInf * ((w.phiB - w.phiA) - (hi > lo ? hi - lo : 0));
            if (hi > lo) {
                Real breaks[2 * integral::kMaxPieces];
                int nb = 0;
                for (int k = 1; k < K.nPieces; ++k) {
                    const Real rk = K.knot[k] * K.h;
                    if (rk * rk - d * d <= w.e * w.e) continue;
                    const Real pk = std::acos(w.e / std::sqrt(rk * rk - d * d));
                    integral::addBreak(breaks, nb, pk, lo, hi);
                    integral::addBreak(breaks, nb, -pk, lo, hi);
                }
                const Real e2 = w.e * w.e, d2 = d * d;
                auto g = [&](Real phi) {
                    const Real cs = std::cos(phi);
                    return K.P(std::sqrt(d2 + e2 / (cs * cs))) - Pd;
                };
                part += integral::integratePieces(g, lo, hi, breaks, nb);
            }
        }
        sum += w.sign * part;
    }
    return sum;
}

// ---------------------------------------------------------------- either dimension

// c_s (eq. I-4) of the element with corners v[0..D) and normal n.
template <int D>
SPH_HOST_DEVICE inline Real gammaDefectElement(const IntegralKernel<D>& K, const Vec<D>& x,
                                               const Vec<D>* v, const Vec<D>& n) {
    if constexpr (D == 2) return gammaDefectSegment(K, x, v[0], v[1], n);
    else return gammaDefectTriangle(K, x, v[0], v[1], v[2], n);
}

// grad gamma_s = (int_s W dS) n_s (eq. I-7).
template <int D>
SPH_HOST_DEVICE inline Vec<D> gradGammaElement(const IntegralKernel<D>& K, const Vec<D>& x,
                                               const Vec<D>* v, const Vec<D>& n) {
    Real s;
    if constexpr (D == 2) s = wIntegralSegment(K, x, v[0], v[1], n);
    else s = wIntegralTriangle(K, x, v[0], v[1], v[2], n);
    return n * s;
}

// Boundary surface terms of the SPH operators per element s (Ferrand et al. 2013, the
// G+ gradient and D- divergence operators; docs/formulation.md eqs. I-9, I-10):
//   momentum (symmetric pressure gradient):
//     gamma_i grad(p)_i / rho_i = sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij
//                                 - sum_s rho_s (p_i/rho_i^2 + p_s/rho_s^2) grad gamma_is
//   continuity (divergence of u):
//     gamma_i drho_i/dt / rho_i = sum_j (m_j/rho_j) u_ij . grad_i W_ij
//                                 - sum_s u_is . grad gamma_is
// The functions return the s-term (the sum over s is subtracted by the caller).
template <int D>
SPH_HOST_DEVICE inline Vec<D> pressureSurfaceTerm(Real pI, Real rhoI, Real pS, Real rhoS,
                                                  const Vec<D>& gradGammaIS) {
    return gradGammaIS * (rhoS * (pI / (rhoI * rhoI) + pS / (rhoS * rhoS)));
}

template <int D>
SPH_HOST_DEVICE inline Real divergenceSurfaceTerm(const Vec<D>& uI, const Vec<D>& uS,
                                                  const Vec<D>& gradGammaIS) {
    return dot(uI - uS, gradGammaIS);
}

// ---------------------------------------------------------------- host helpers

// gamma(x) = 1 - sum_s c_s over all elements (a brute-force loop: pre-processing and tests;
// a solver uses the per-element functions on its neighbour list of elements).
template <int D>
Real gammaAt(const IntegralKernel<D>& K, const Vec<D>& x, const BoundaryElementSet<D>& e);

template <int D>
Vec<D> gradGammaAt(const IntegralKernel<D>& K, const Vec<D>& x, const BoundaryElementSet<D>& e);

} // namespace sph
