#pragma once
// How the INTEGRAL pair loop (physics/ForceEvaluationIntegral.h) treats the particle's own
// pressure next to a wall: policy types, so that the form not chosen is not compiled into the
// loop (docs/formulation.md, eqs. I-9 and I-9w; docs/boundary-conditions.md "INTEGRAL").
//
// The symmetric form of eq. I-9 (Ferrand et al. 2013),
//   -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad W_ij + S_i,
// cancels a uniform pressure only where the lattice's kernel-gradient sum
// G_i = sum_j V_j grad W_ij equals grad gamma_i. Next to a wall it does not (in 3-D at h/dp 1.5
// G_i exceeds grad gamma_i by 3.7 % by a face, 5.7 % by an edge, 7.8 % in a corner), and the
// difference is multiplied by the absolute pressure: -2 (p_i/rho_i) (G_i - grad gamma_i).
//
// IntegralSymmetricPressure: eq. I-9 as it is.
// IntegralWallLatticePressure: eqs. I-9w and I-10w. The lattice's view of the wall is taken from the wall
//   particles: sphPreProcess fills the walls with the fluid's lattice continued
//   (geometry/InitialParticles.h: the lattice points within nLayers = ceil(R/dp) behind the
//   wall), so on that lattice sum over all particles of V_j grad W_ij = 0 away from a free
//   surface and the fluid's G_i = -G^w_i, G^w_i = sum over the wall particles of V_j grad W_ij.
//   The wall's lattice defect is then -(G^w_i + grad gamma_i), and
//     dv_i/dt (I-9) - (1/gamma_i) w_i (2 p_i/rho_i) (G^w_i + grad gamma_i)       (p_i > 0)
//   cancels it for the particle's own pressure: a uniform p next to a wall then gives 0 on the
//   lattice, while what the fluid's own arrangement does is untouched (at a free surface the
//   symmetric form's p_i term, which makes p -> 0 there, stays; the disorder of the fluid is
//   still pushed apart by it). It is a per-particle term, not a pair term: the fluid's momentum
//   is no longer conserved pair by pair next to walls (it is not anyway: the wall terms S_i are
//   per particle). w_i guards a wall without its wall particles (a scene built by hand, a
//   surface with fewer layers behind it), where the correction would remove the whole p_i part
//   of the wall term: it compares the wall particles' coverage psi_i = sum over the wall
//   particles of V_j W_ij with the wall's share of the kernel, 1 - gamma_i (a wall filled with
//   the lattice covers it: psi_i/(1 - gamma_i) is 0.39-0.92 by the wedge case's axis-aligned
//   walls and 0.43-6.7 on its staircase slopes, gamma_i < 0.99, tests/physics/
//   IntegralWedgeLatticeTest.cpp; 0 without wall particles). w_i = 1 while
//   psi_i >= kFull (1 - gamma_i), falling linearly to 0 at kNone (1 - gamma_i); below kNone only
//   at the support's edge of a filled wall (gamma_i > 0.99), where d_i is small.
//   Why not the size of the defect d_i itself (the guard of sessions 6-7, w_i = 1 below
//   0.25 |grad gamma_i|, 0 above 0.5): the correction -(2 p_i/rho_i) d_i is the gradient of
//   sum_wall V_j W_ij + gamma_i, a conservative force for a frozen p_i, but w_i(x) d_i(x) is not
//   one where w_i varies; at h/dp 1.3 the second row by a wall (|d_i| 0.39 |grad gamma_i|) and
//   the wedge's staircase (0.3-3) sit in or past that ramp, and the still water over the wedge
//   gained energy from it (dp 0.02, 0-2 s: mean kinetic energy 9e-3 M g H, against 5.5e-3 with
//   the symmetric form and 8e-4 with w_i = 1; docs/boundary-conditions.md "The guard").
//   I-10w: the continuity term rho_i sum_j V_j v_ij . grad W_ij - rho_i T_i has the same defect
//   for the particle's own velocity, rho_i v_i . (G_i - grad gamma_i); + w_i rho_i v_i .
//   (G^w_i + grad gamma_i) removes it (wherever grad gamma_i != 0, whatever p_i).

#include "core/Vec.h"

#include <cmath>

namespace sph {

struct IntegralSymmetricPressure {
    static constexpr bool wallLattice = false;
    static constexpr bool continuity = false;
    static const char* name() { return "symmetric pressure (I-9)"; }
};

struct IntegralWallLatticePressure {
    static constexpr bool wallLattice = true;   // the finish step sums G^w_i over the wall particles
    // and the same for the continuity equation's own-velocity part (eq. I-10w):
    // drho_i += (1/gamma_i) w_i rho_i v_i . (G^w_i + grad gamma_i)
    static constexpr bool continuity = true;
    static const char* name() { return "wall-lattice pressure and continuity (I-9w, I-10w)"; }
    static constexpr Real kFull = Real(0.3), kNone = Real(0.15);
    // w_i from the wall particles' coverage psi = sum_wall V_j W_ij and gamma_i
    static SPH_HOST_DEVICE Real weight(Real psi, Real gamma) {
        const Real wallShare = 1 - gamma;
        if (psi >= kFull * wallShare) return 1;   // also gamma_i >= 1 (no wall in the kernel)
        if (psi <= kNone * wallShare) return 0;
        return (psi - kNone * wallShare) / ((kFull - kNone) * wallShare);
    }
};

// Which a force model is built with (physics/ForceModelIntegral.h).
enum class IntegralPressureForm { symmetric, wallLattice };

} // namespace sph
