#pragma once
// Quintic spline kernel (Morris, Fox & Zhu 1997), support 3h:
//   W = s_D [(3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5]  (terms dropped where their base is negative),
//   s_2 = 7/(478 pi h^2),  s_3 = 1/(120 pi h^3).

#include "core/Config.h"

#include <numbers>

namespace sph {

template <int D>
struct QuinticSpline {
    static constexpr Real supportOverH = 3;

    Real h, invH, sD;

    explicit QuinticSpline(Real hIn) : h(hIn), invH(1 / hIn) {
        sD = D == 2 ? Real(7) / (478 * std::numbers::pi * h * h)
                    : Real(1) / (120 * std::numbers::pi * h * h * h);
    }

    SPH_HOST_DEVICE Real support() const { return supportOverH * h; }

    SPH_HOST_DEVICE Real W(Real r) const {
        const Real q = r * invH;
        if (q >= 3) return 0;
        auto p5 = [](Real t) { const Real t2 = t * t; return t2 * t2 * t; };
        Real w = p5(3 - q);
        if (q < 2) w -= 6 * p5(2 - q);
        if (q < 1) w += 15 * p5(1 - q);
        return sD * w;
    }

    // F = (1/r) dW/dr, dW/dq = -5 s_D [(3-q)^4 - 6 (2-q)^4 + 15 (1-q)^4]. The bracket vanishes
    // at q = 0 like q, so F is finite there; r = 0 itself is never evaluated (self pair skipped).
    SPH_HOST_DEVICE Real F(Real r) const {
        const Real q = r * invH;
        if (q >= 3) return 0;
        auto p4 = [](Real t) { const Real t2 = t * t; return t2 * t2; };
        Real d = p4(3 - q);
        if (q < 2) d -= 6 * p4(2 - q);
        if (q < 1) d += 15 * p4(1 - q);
        return Real(-5) * sD * d * invH / r;
    }
};

} // namespace sph
