#pragma once
// Everything the LUST wall mode needs at run time, built once at start-up (FluidSolver's
// boundary: lust hook): the signed-distance grid of the walls (boundary/WallDistanceField.h)
// from the wall particles' normals and distances (core/BoundaryParticleData.h), the stencil
// table (boundary/LustStencil.h), and each particle's acceleration from its fictitious
// particles at the last force evaluation, from which the force on the walls follows.

#include "boundary/LustKeptStencil.h"
#include "boundary/LustStencil.h"
#include "boundary/WallDistanceField.h"
#include "boundary/WallModes.h"
#include "core/BoundaryParticleData.h"
#include "core/ParticleSet.h"
#include "neighbours/CellGrid.h"
#include "physics/PhysicsParameters.h"

#include <vector>

namespace sph {

template <int D>
class LustBoundary {
public:
    // Grid cells of dp/2 over [lo, hi] widened by the support; every wall particle of P must
    // have an entry (by id) in walls. Throws sph::RunError naming the first one that has not.
    void build(const ParticleSet<D>& P, const BoundaryParticleData<D>& walls, Real dp, Real support,
               const PhysicsParameters<D>& prm, const Vec<D>& lo, const Vec<D>& hi);

    // The pair loop's input for n particles (sizes the per-particle output).
    const LustInput<D>& input(std::size_t n);

    const WallDistanceField<D>& field() const { return field_; }
    const LustStencil<D>& stencil() const { return stencil_; }
    // the stencil's solid offsets per lattice node (boundary/LustKeptStencil.h)
    const LustKeptStencil<D>& keptStencil() const { return kept_; }
    // dv_i/dt of each particle from its fictitious particles at the last evaluation (zero for
    // wall particles and fluid particles away from walls), in the solver's current order.
    const std::vector<Vec<D>>& wallAcceleration() const { return wallAcc_; }

    // Force of the fluid on the walls, indexed by wall particle id (0..maxWallId): the
    // reaction -m_i a_i^wall of every fluid particle i, given whole to the wall particle
    // nearest to i (within the neighbour stencil of grid). Only its sum over all wall particles
    // is meaningful (the total wall force, tests/boundary/LustTest.cpp,
    // tests/functions/ForcesBoundaryTest.cpp); the share of one patch or face is not: a bottom
    // corner particle's floor support lands on the side wall. The forces function object does
    // not use it: it sends each fictitious pair's reaction to the wall particle at x_k
    // (functions/ForcesLust.h).
    std::vector<Vec<D>> wallParticleForces(const ParticleSet<D>& P, const CellGrid<D>& grid) const;

private:
    WallDistanceField<D> field_;
    LustStencil<D> stencil_;
    LustKeptStencil<D> kept_;
    LustInput<D> in_;
    std::vector<Vec<D>> wallAcc_;
    Real support_ = 0;
};

} // namespace sph
