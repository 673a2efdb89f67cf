#pragma once
// Tait equation of state (Batchelor 1967; Monaghan 1994): p = B [(rho/rho0)^gamma - 1],
// B = c0^2 rho0 / gamma; speed of sound c = c0 (rho/rho0)^((gamma-1)/2).
// For an integer gamma (7 for water) the powers are products, not pow() calls: the equation
// of state runs for every particle twice a step and pow() was 6 % of a 2-D run.

#include "core/Config.h"

#include <cmath>

namespace sph {

SPH_HOST_DEVICE inline Real integerPower(Real x, int n) {
    Real r = 1;
    for (; n > 0; n >>= 1, x *= x)
        if (n & 1) r *= x;
    return r;
}

struct TaitEquationOfState {
    Real rho0, gamma, B, c0;

    // gamma as an integer, and (gamma-1)/2 as an integer, or -1 where they are not integers.
    SPH_HOST_DEVICE int gammaInt() const {
        return gamma == std::floor(gamma) && gamma > 0 && gamma < 64 ? int(gamma) : -1;
    }

    SPH_HOST_DEVICE Real pressure(Real rho) const {
        const int n = gammaInt();
        const Real r = rho / rho0;
        return B * ((n > 0 ? integerPower(r, n) : std::pow(r, gamma)) - 1);
    }
    SPH_HOST_DEVICE Real soundSpeed(Real rho) const {
        const int n = gammaInt();
        const Real r = rho / rho0;
        if (n > 0 && (n - 1) % 2 == 0) return c0 * integerPower(r, (n - 1) / 2);
        return c0 * std::pow(r, Real(0.5) * (gamma - 1));
    }
    // Inverse: the density that carries pressure p.
    SPH_HOST_DEVICE Real density(Real p) const {
        return rho0 * std::pow(p / B + 1, 1 / gamma);
    }
};

} // namespace sph
