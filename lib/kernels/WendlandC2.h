#pragma once
// Wendland C2 kernel (Wendland 1995), support 2h:
//   W(q) = a_D (1 - q/2)^4 (2q + 1),  q = r/h,  a_2 = 7/(4 pi h^2),  a_3 = 21/(16 pi h^3).

#include "core/Config.h"

#include <numbers>

namespace sph {

template <int D>
struct WendlandC2 {
    static constexpr Real supportOverH = 2;

    Real h, invH, aD;

    explicit WendlandC2(Real hIn) : h(hIn), invH(1 / hIn) {
        aD = D == 2 ? Real(7) / (4 * std::numbers::pi * h * h)
                    : Real(21) / (16 * std::numbers::pi * h * h * h);
    }

    SPH_HOST_DEVICE Real support() const { return supportOverH * h; }

    SPH_HOST_DEVICE Real W(Real r) const {
        const Real q = r * invH;
        if (q >= 2) return 0;
        const Real t = 1 - Real(0.5) * q;
        const Real t2 = t * t;
        return aD * t2 * t2 * (2 * q + 1);
    }

    // F(r) = (1/r) dW/dr, so that grad_i W_ij = F(r_ij) * (x_i - x_j).
    // dW/dr = a_D/h * (-5 q (1 - q/2)^3)  ->  F = -5 a_D/h^2 (1 - q/2)^3.
    SPH_HOST_DEVICE Real F(Real r) const {
        const Real q = r * invH;
        if (q >= 2) return 0;
        const Real t = 1 - Real(0.5) * q;
        return Real(-5) * aD * invH * invH * t * t * t;
    }
};

} // namespace sph
