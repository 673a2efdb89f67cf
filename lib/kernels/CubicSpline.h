#pragma once
// Cubic B-spline kernel (Monaghan & Lattanzio 1985), support 2h:
//   W = s_D (1 - 1.5 q^2 + 0.75 q^3)  for 0 <= q < 1,   s_D 0.25 (2 - q)^3  for 1 <= q < 2,
//   s_2 = 10/(7 pi h^2),  s_3 = 1/(pi h^3).

#include "core/Config.h"

#include <numbers>

namespace sph {

template <int D>
struct CubicSpline {
    static constexpr Real supportOverH = 2;

    Real h, invH, sD;

    explicit CubicSpline(Real hIn) : h(hIn), invH(1 / hIn) {
        sD = D == 2 ? Real(10) / (7 * std::numbers::pi * h * h)
                    : Real(1) / (std::numbers::pi * h * h * h);
    }

    SPH_HOST_DEVICE Real support() const { return supportOverH * h; }

    SPH_HOST_DEVICE Real W(Real r) const {
        const Real q = r * invH;
        if (q >= 2) return 0;
        if (q < 1) return sD * (1 - Real(1.5) * q * q + Real(0.75) * q * q * q);
        const Real t = 2 - q;
        return sD * Real(0.25) * t * t * t;
    }

    // F = (1/r) dW/dr: dW/dq = s_D (-3 q + 2.25 q^2) or -0.75 s_D (2 - q)^2; dr = h dq.
    // For q < 1, dW/dq / q = s_D (-3 + 2.25 q) stays finite at r = 0.
    SPH_HOST_DEVICE Real F(Real r) const {
        const Real q = r * invH;
        if (q >= 2) return 0;
        if (q < 1) return sD * invH * invH * (Real(-3) + Real(2.25) * q);
        const Real t = 2 - q;
        return Real(-0.75) * sD * t * t * invH / r;
    }
};

} // namespace sph
