#pragma once
// Tait equation of state (Batchelor 1967; Monaghan 1994): p = B [(rho/rho0)^gamma - 1],
// B = c0^2 rho0 / gamma; speed of sound c = c0 (rho/rho0)^((gamma-1)/2).

#include "core/Config.h"

#include <cmath>

namespace sph {

struct TaitEquationOfState {
    Real rho0, gamma, B, c0;

    SPH_HOST_DEVICE Real pressure(Real rho) const {
        return B * (std::pow(rho / rho0, gamma) - 1);
    }
    SPH_HOST_DEVICE Real soundSpeed(Real rho) const {
        return c0 * std::pow(rho / rho0, Real(0.5) * (gamma - 1));
    }
    // Inverse: the density that carries pressure p.
    SPH_HOST_DEVICE Real density(Real p) const {
        return rho0 * std::pow(p / B + 1, 1 / gamma);
    }
};

} // namespace sph
