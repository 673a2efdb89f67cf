#pragma once
// One-dimensional quadrature for the INTEGRAL boundary terms: the 7-point Gauss / 15-point
// Kronrod pair on each interval (Piessens et al. 1983, QUADPACK qk15), bisected until
// |K15 - G7| is below the interval's share of the tolerance (an a-posteriori estimate of the
// Gauss rule's error; the accepted Kronrod value is far more accurate than the estimate).
// Fixed-size stack, no recursion, no std:: containers: usable in pair loops.

#include "core/Config.h"

#include <cmath>

namespace sph::integral {

template <class F>
SPH_HOST_DEVICE inline Real gauss8(const F& f, Real a, Real b) {
    // Nodes and weights of the 8-point Gauss-Legendre rule on [-1, 1] (Abramowitz & Stegun 25.4.30).
    constexpr Real x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                           0.9602898564975363};
    constexpr Real w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                           0.1012285362903763};
    const Real c = Real(0.5) * (a + b), r = Real(0.5) * (b - a);
    Real s = 0;
    for (int i = 0; i < 4; ++i) s += w[i] * (f(c - r * x[i]) + f(c + r * x[i]));
    return s * r;
}

// Kronrod 15-point value of f over [a, b]; err = |K15 - G7|.
template <class F>
SPH_HOST_DEVICE inline Real kronrod15(const F& f, Real a, Real b, Real& err) {
    constexpr Real xk[8] = {0.991455371120812639, 0.949107912342758525, 0.864864423359769073,
                            0.741531185599394440, 0.586087235467691130, 0.405845151377397167,
                            0.207784955007898468, 0.0};
    constexpr Real wk[8] = {0.022935322010529225, 0.063092092629978553, 0.104790010322250184,
                            0.140653259715525919, 0.169004726639267903, 0.190350578064785410,
                            0.204432940075298892, 0.209482141084727828};
    constexpr Real wg[4] = {0.129484966168869693, 0.279705391489276668, 0.381830050505118945,
                            0.417959183673469388};   // Gauss nodes are xk[1], xk[3], xk[5], xk[7]
    const Real c = Real(0.5) * (a + b), r = Real(0.5) * (b - a);
    const Real fc = f(c);
    Real k = wk[7] * fc, g = wg[3] * fc;
    for (int i = 0; i < 7; ++i) {
        const Real s = f(c - r * xk[i]) + f(c + r * xk[i]);
        k += wk[i] * s;
        if (i % 2 == 1) g += wg[i / 2] * s;
    }
    err = std::fabs((k - g) * r);
    return k * r;
}

// Integral of f over [a, b] to an absolute error of about tol (b > a not required).
template <class F>
SPH_HOST_DEVICE inline Real integrateAdaptive(const F& f, Real a, Real b, Real tol = Real(1e-13)) {
    if (!(b != a)) return 0;
    constexpr int maxDepth = 24;
    struct Segment {
        Real a, b;
        int depth;
    };
    Segment stack[maxDepth + 2];
    int top = 0;
    stack[top++] = {a, b, 0};
    const Real invLength = 1 / std::fabs(b - a);
    Real sum = 0;
    while (top > 0) {
        const Segment s = stack[--top];
        Real err;
        const Real value = kronrod15(f, s.a, s.b, err);
        if (err <= tol * std::fabs(s.b - s.a) * invLength || s.depth >= maxDepth) {
            sum += value;
        } else {
            const Real m = Real(0.5) * (s.a + s.b);
            stack[top++] = {m, s.b, s.depth + 1};
            stack[top++] = {s.a, m, s.depth + 1};
        }
    }
    return sum;
}

} // namespace sph::integral
