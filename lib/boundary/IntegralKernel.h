#pragma once
// Radial moments of an SPH kernel, exactly, for the INTEGRAL wall condition
// (docs/formulation.md, section "INTEGRAL boundary: renormalisation and surface terms").
//
// Every kernel of lib/kernels is a piecewise polynomial in q = r/h. Integrating a polynomial
// is exact, so the three radial functions the boundary integrals need are computed here in
// closed form, piece by piece, once per kernel and h:
//   M(r) = omega_D int_0^r s^(D-1) W(s) ds        kernel mass inside radius r (M(R) = 1),
//                                                   omega_2 = 2 pi, omega_3 = 4 pi   [eq. I-3]
//   P(r) = int_0^r W(s) s ds                       (3-D surface integral of W)     [eq. I-8]
//   Q(r) = int_0^r M(s) / s^2 ds                   (3-D only; M ~ s^3 at 0)         [eq. I-6]
// The arguments are clamped to the support radius R: the callers never need r > R.
//
// Plain arrays only, so the evaluation functions can run inside pair loops (SPH_HOST_DEVICE).
// tests/boundary/IntegralGammaTest.cpp checks W against lib/kernels and M, P, Q against
// independent quadrature.

#include "core/Config.h"
#include "kernels/CubicSpline.h"
#include "kernels/QuinticSpline.h"
#include "kernels/WendlandC2.h"

#include <cmath>
#include <numbers>

namespace sph {

namespace integral {

constexpr int kMaxPieces = 3;
constexpr int kMaxCoef = 12;   // degree <= 11: W has degree 5, M adds D

SPH_HOST_DEVICE inline Real horner(const Real* c, int n, Real x) {
    Real s = 0;
    for (int j = n - 1; j >= 0; --j) s = s * x + c[j];
    return s;
}

// Coefficients of (a - q)^n, added with weight `scale` into c (c[j] multiplies q^j).
inline void addPower(Real* c, Real scale, Real a, int n) {
    Real binom = 1;   // C(n, j)
    for (int j = 0; j <= n; ++j) {
        c[j] += scale * binom * std::pow(a, n - j) * ((j % 2) ? -1 : 1);
        binom = binom * (n - j) / (j + 1);
    }
}

} // namespace integral

template <int D>
struct IntegralKernel {
    static_assert(D == 2 || D == 3, "2-D or 3-D");
    Real h = 0, invH = 0, R = 0, qR = 0;
    int nPieces = 0;
    Real knot[integral::kMaxPieces + 1] = {};   // in q; knot[0] = 0, knot[nPieces] = qR
    Real w[integral::kMaxPieces][integral::kMaxCoef] = {};   // W(r) = sum w_j q^j
    Real m[integral::kMaxPieces][integral::kMaxCoef] = {};   // M(r) = sum m_j q^j
    Real p[integral::kMaxPieces][integral::kMaxCoef] = {};   // P(r) = sum p_j q^j
    // Q(r) = qOff_k + (-qm0_k / q + qm1_k ln q + sum qc_j q^j) / h on piece k   (3-D)
    Real qc[integral::kMaxPieces][integral::kMaxCoef] = {};
    Real qm0[integral::kMaxPieces] = {}, qm1[integral::kMaxPieces] = {},
         qOff[integral::kMaxPieces] = {};
    Real PofR = 0, QofR = 0;   // P(R), Q(R) (3-D), set once by makeIntegralKernel

    SPH_HOST_DEVICE int piece(Real q) const {
        int k = 0;
        while (k + 1 < nPieces && q >= knot[k + 1]) ++k;
        return k;
    }
    SPH_HOST_DEVICE Real clampQ(Real r) const {
        const Real q = r * invH;
        return q < qR ? q : qR;
    }
    SPH_HOST_DEVICE Real W(Real r) const {
        const Real q = r * invH;
        if (q >= qR) return 0;
        return integral::horner(w[piece(q)], integral::kMaxCoef, q);
    }
    SPH_HOST_DEVICE Real M(Real r) const {
        const Real q = clampQ(r);
        return integral::horner(m[piece(q)], integral::kMaxCoef, q);
    }
    SPH_HOST_DEVICE Real P(Real r) const {
        const Real q = clampQ(r);
        return integral::horner(p[piece(q)], integral::kMaxCoef, q);
    }
    SPH_HOST_DEVICE Real Q(Real r) const {
        const Real q = clampQ(r);
        const int k = piece(q);
        Real g = q * integral::horner(qc[k], integral::kMaxCoef, q);   // qc[j] multiplies q^(j+1)
        if (qm0[k] != 0) g -= qm0[k] / q;
        if (qm1[k] != 0) g += qm1[k] * std::log(q);
        return qOff[k] + g * invH;
    }
};

// Builds the moments from W(r) = norm * poly_k(q) on [knots[k], knots[k+1]).
template <int D>
IntegralKernel<D> makeIntegralKernel(Real h, Real norm, int nPieces, const Real* knots,
                                     const Real (*poly)[integral::kMaxCoef]) {
    using namespace integral;
    IntegralKernel<D> k;
    k.h = h;
    k.invH = 1 / h;
    k.nPieces = nPieces;
    for (int i = 0; i <= nPieces; ++i) k.knot[i] = knots[i];
    k.qR = knots[nPieces];
    k.R = k.qR * h;
    const Real omega = D == 2 ? 2 * std::numbers::pi : 4 * std::numbers::pi;
    const Real hD = D == 2 ? h * h : h * h * h;
    Real Mk = 0, Pk = 0, Qk = 0;   // values at the piece's left knot
    for (int i = 0; i < nPieces; ++i) {
        const Real q0 = knots[i], q1 = knots[i + 1];
        for (int j = 0; j < kMaxCoef; ++j) k.w[i][j] = norm * poly[i][j];
        // M: antiderivative of omega norm h^D u^(D-1) poly(u), shifted to M(q0) at q0.
        for (int j = 0; j + D < kMaxCoef; ++j) k.m[i][j + D] = omega * norm * hD * poly[i][j] / (j + D);
        k.m[i][0] = 0;
        k.m[i][0] = Mk - horner(k.m[i], kMaxCoef, q0);
        // P: antiderivative of norm h^2 u poly(u).
        for (int j = 0; j + 2 < kMaxCoef; ++j) k.p[i][j + 2] = norm * h * h * poly[i][j] / (j + 2);
        k.p[i][0] = 0;
        k.p[i][0] = Pk - horner(k.p[i], kMaxCoef, q0);
        // Q (3-D): antiderivative of M(u)/u^2 term by term:
        //   G(u) = -m0/u + m1 ln u + sum_{j>=2} m_j u^(j-1)/(j-1); on the first piece M ~ u^3.
        auto G = [&](Real q) {
            Real g = q * horner(k.qc[i], kMaxCoef, q);
            if (k.qm0[i] != 0) g -= k.qm0[i] / q;
            if (k.qm1[i] != 0) g += k.qm1[i] * std::log(q);
            return g;
        };
        if (D == 3) {
            k.qm0[i] = i == 0 ? 0 : k.m[i][0];
            k.qm1[i] = i == 0 ? 0 : k.m[i][1];
            for (int j = 2; j < kMaxCoef; ++j) k.qc[i][j - 2] = k.m[i][j] / (j - 1);
            k.qOff[i] = Qk - (q0 > 0 ? G(q0) : 0) / h;
            Qk = k.qOff[i] + G(q1) / h;
        }
        Mk = horner(k.m[i], kMaxCoef, q1);
        Pk = horner(k.p[i], kMaxCoef, q1);
    }
    k.PofR = k.P(k.R);
    k.QofR = D == 3 ? k.Q(k.R) : 0;
    return k;
}

// The kernels of lib/kernels as piecewise polynomials (the same formulas as their headers).
template <int D>
IntegralKernel<D> integralKernel(const WendlandC2<D>& K) {
    // (1 - q/2)^4 (2q + 1) = 1 - 5/2 q^2 + 5/2 q^3 - 15/16 q^4 + 1/8 q^5
    Real poly[1][integral::kMaxCoef] = {{1, 0, -2.5, 2.5, -15.0 / 16, 1.0 / 8}};
    const Real knots[2] = {0, 2};
    return makeIntegralKernel<D>(K.h, K.aD, 1, knots, poly);
}

template <int D>
IntegralKernel<D> integralKernel(const CubicSpline<D>& K) {
    Real poly[2][integral::kMaxCoef] = {{1, 0, -1.5, 0.75}, {}};
    integral::addPower(poly[1], 0.25, 2, 3);
    const Real knots[3] = {0, 1, 2};
    return makeIntegralKernel<D>(K.h, K.sD, 2, knots, poly);
}

template <int D>
IntegralKernel<D> integralKernel(const QuinticSpline<D>& K) {
    Real poly[3][integral::kMaxCoef] = {};
    for (int i = 0; i < 3; ++i) integral::addPower(poly[i], 1, 3, 5);
    for (int i = 0; i < 2; ++i) integral::addPower(poly[i], -6, 2, 5);
    integral::addPower(poly[0], 15, 1, 5);
    const Real knots[4] = {0, 1, 2, 3};
    return makeIntegralKernel<D>(K.h, K.sD, 3, knots, poly);
}

} // namespace sph
