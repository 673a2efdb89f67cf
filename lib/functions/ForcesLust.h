#pragma once
// forces with boundary: lust (functions/Forces.h, docs/postprocessing.md "forces"): the force
// of the fluid on the walls recomputed from the sampled particles with the solver's own
// fictitious-particle code (boundary/LustFictitious.h addLustFictitious, the function the pair
// loop calls for each fluid particle), so sphFoam (runtime) and sphPostProcess (offline, from
// state.h5 and constant/boundaryParticles.h5) compute the same numbers from the same state.
//
// For each fluid particle i near a wall and each of its kept fictitious particles k, the pair's
// pressure term -m_k (p_i + p_k)/(rho_i rho_k) grad W_ik and viscous term (the case's policy
// with the Takeda mirrored velocity) are taken apart: the viscosity policy handed to
// addLustFictitious is a wrapper that, called once per pair, recomputes the pair's pressure term
// as addLustFictitious does and evaluates the real policy into its own sum. Summed over k they
// are the solver's a_i^wall (to round-off: the additions run in another order).
// The reaction -m_i a_ik of each pair acts on the wall particle at x_k (the stencil stands on
// the case lattice, as the wall particles do; the nearest wall particle, ties to the lower id),
// as a DBC wall particle takes the reaction of its own pair force; a patch sums its wall
// particles, with the wall particle's position as the lever of the moment. (Giving i's whole
// reaction to the wall particle nearest to x_i, as LustBoundary::wallParticleForces does, put
// the floor's support of a bottom-corner particle on the side wall whenever that particle sat
// nearer the side wall: docs/postprocessing.md "forces".)
// Evaluated at the sampled state (the end of the step at runtime), not at the solver's last
// (mid-step) evaluation.

#include "core/BoundaryParticleData.h"
#include "core/ParticleSet.h"
#include "functions/FunctionContext.h"
#include "functions/ForcesPatch.h"

#include <memory>
#include <vector>

namespace sph {

template <int D>
class LustBoundary;

template <int D>
class LustWallForces {
public:
    // Reads <case>/constant/boundaryParticles.h5 (the wall normals the solver's distance grid
    // is built from). Throws sph::RunError if it is missing or the state lacks the domain.
    explicit LustWallForces(const FunctionContext& ctx);
    ~LustWallForces();

    WallForces sum(const ParticleSet<D>& P, const std::vector<FunctionContext::WallPatch>& patches,
                   const Vector3& cofr);

    // The last sum's force on each wall particle (in the order of wallIds()): pressure, viscous.
    const std::vector<Vec<D>>& pressurePerWall() const { return fp_; }
    const std::vector<Vec<D>>& viscousPerWall() const { return fv_; }
    const ParticleSet<D>& walls() const { return walls_; }

private:
    void build(const ParticleSet<D>& P);

    FunctionContext ctx_;
    BoundaryParticleData<D> data_;
    std::unique_ptr<LustBoundary<D>> lust_;
    ParticleSet<D> walls_;              // the wall particles, by id
    std::vector<Vec<D>> fp_, fv_;       // per wall particle (walls_ order)
};

} // namespace sph
