#pragma once
// Free-surface particles for freeSurface refinement regions (docs/variable-resolution.md,
// "freeSurface regions"), by the divergence of the position vector (Lee et al. 2008, J. Comput.
// Phys. 227; Marrone et al. 2010)
//     div r_i = - sum_j (m_j / rho_j) x_ij . grad_i W(|x_ij|, h_i)     (j: every particle)
// which equals the dimension D wherever the support of i is filled with fluid or wall particles
// (next to a DBC wall too: the wall particles fill it) and falls to about D/2 at a flat free
// surface, less at a crest or on a drop. A fluid particle with div r_i < fraction D is a
// free-surface particle. Measured on a tank lattice at h/dp = 1.3 (Wendland C2, 2-D,
// FreeSurfaceDetection.FlatSurfaceRowIsFound): inside 2 within 2.6 %, the row under the surface
// >= 1.87, the surface row 1.25 (corners) to 1.46. Lee et al.'s 1.5 would leave the surface row
// 0.04 below it; the fraction 0.83 (1.66 in 2-D) lies midway between the two rows. 3-D (2.49)
// is not measured. The kernel sum (Shepard) separates the rows less
// well with the Wendland kernel at h/dp = 1.3 (measured: surface row 0.79-0.84 against 1.0
// inside), hence the divergence. Wendland C2 only (the only kernel variable resolution runs with).

#include "core/ParticleSet.h"

#include <vector>

namespace sph {

inline constexpr Real kFreeSurfaceDivergenceFraction = 0.83;

// div r_i for every fluid particle (zero for the others, which are not evaluated).
template <int D>
std::vector<Real> positionDivergence(const ParticleSet<D>& P);

// Positions of the fluid particles with div r_i < threshold (0: kFreeSurfaceDivergenceFraction D).
template <int D>
std::vector<Vec<D>> freeSurfaceParticles(const ParticleSet<D>& P, Real threshold = 0);

} // namespace sph
