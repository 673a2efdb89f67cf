#pragma once
// Constants of one run, resolved from the dictionaries once at start-up.

#include "core/Config.h"
#include "core/Vec.h"

namespace sph {

template <int D>
struct PhysicsParameters {
    Real rho0 = 1000;
    Real gamma = 7;
    Real c0 = 0;            // reference speed of sound
    Real B = 0;             // Tait stiffness c0^2 rho0 / gamma
    Vec<D> gravity{};
    Real h = 0;             // uniform smoothing length (the uniform-resolution fast path)
    Real eta2 = 0;          // 0.01 h^2, keeps 1/(r^2 + eta^2) finite (Monaghan 1992)
    Real alpha = 0;         // artificial viscosity coefficient
    Real nu = 0;            // laminar kinematic viscosity
    Real delta = 0;         // delta-SPH density diffusion coefficient
};

} // namespace sph
