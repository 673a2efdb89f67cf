#pragma once
// One WCSPH time step, in the order of the algorithm:
//   prepareStep(): exclude particles that left the domain, sort by cell (the one neighbour
//                  search of the step), equation of state, forces at t^n, allowed deltaT;
//   advance(dt):   the time scheme (symplectic predictor-corrector, or Verlet);
//   adapt(t):      variable resolution only: split and coalesce (adaptivity/ResolutionAdapter.h).
// The solver owns the particles and the scratch arrays; it knows no file format.

#include "adaptivity/ResolutionAdapter.h"
#include "boundary/IntegralBoundary.h"
#include "boundary/LustBoundary.h"
#include "core/BoundaryParticleData.h"
#include "core/ParticleSet.h"
#include "core/Settings.h"
#include "neighbours/CellGrid.h"
#include "physics/ForceModel.h"
#include "physics/PhysicsParameters.h"
#include "physics/TaitEquationOfState.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace sph {

struct StepTimings {
    double neighbours = 0;     // exclusion, cell sort and reorder [s]
    double interactions = 0;   // equation of state and pair loops [s]
    double integration = 0;    // time scheme updates and guard checks [s]
    double adaptivity = 0;     // splitting and coalescing [s] (variable resolution only)
};

template <int D>
struct DomainBox {
    Vec<D> lo, hi;
    bool contains(const Vec<D>& x) const {
        for (int k = 0; k < D; ++k)
            if (!(x[k] >= lo[k] && x[k] <= hi[k])) return false;
        return true;
    }
};

template <int D>
class FluidSolver {
public:
    FluidSolver(ParticleSet<D> particles, const PhysicsParameters<D>& prm, const Schemes& schemes,
                const ViscositySettings& viscosity, const DomainBox<D>& domain, Real maxCo);

    // Excludes particles outside the domain, sorts, evaluates forces at the current state and
    // returns the largest stable deltaT (CFL, force and viscous limits; DESIGN.md deltaT: auto).
    Real prepareStep();
    // Advances the state by dt with the chosen time scheme (call after prepareStep).
    void advance(Real dt);
    // Puts back the state at the start of the last step (the guard's last good state).
    void restoreStepStart();

    ParticleSet<D>& particles() { return P_; }
    const ParticleSet<D>& particles() const { return P_; }
    const std::vector<Real>& pressure() const { return p_; }   // at the last force evaluation
    void updatePressure();                                      // p from the current density

    const PhysicsParameters<D>& parameters() const { return prm_; }
    const ForceModel<D>& forceModel() const { return *model_; }
    TimeScheme scheme() const { return scheme_; }

    // Particles that left the domain: excluded from the computation, kept on record.
    const std::vector<std::int64_t>& excludedIds() const { return excluded_; }
    void setExcludedIds(std::vector<std::int64_t> ids) { excluded_ = std::move(ids); }
    std::size_t lastExcludedCount() const { return lastExcluded_; }

    // Verlet's state at t^(n-1) and its step counter, needed for an exact restart.
    std::vector<Vec<D>>& verletPreviousVelocity() { return vPrev_; }
    std::vector<Real>& verletPreviousDensity() { return rhoPrev_; }
    std::int64_t& verletStepCounter() { return verletCounter_; }

    // boundary: lust: the wall particles' normals and distances (constant/boundaryParticles.h5)
    // and the lattice spacing build the signed-distance grid and the stencil; call once before
    // the first prepareStep. DBC cases never call it and carry nothing of LUST.
    void setLustWalls(const BoundaryParticleData<D>& walls, Real dp);
    const LustBoundary<D>* lust() const { return lust_.get(); }   // null unless boundary: lust
    // LUST only: force of the fluid on each wall particle's share of the wall, by wall id
    // (boundary/LustBoundary.h); empty for DBC.
    std::vector<Vec<D>> lustWallParticleForces() const;

    // boundary: integral: the wall surfaces' boundary elements (constant/boundaryElements) bind
    // the INTEGRAL force model (physics/ForceModelIntegral.h, boundary/IntegralBoundary.h); call
    // once before the first prepareStep. anchorEvery: exact gamma every that many evaluations,
    // transported in between (1: always exact); dp: the lattice spacing (the impermeability
    // safeguard acts within dp/4 of a wall, boundary/IntegralBoundary.h).
    void setIntegralWalls(BoundaryElementSet<D> elements, const Schemes& schemes, const ViscositySettings& viscosity,
                          int anchorEvery, Real dp);
    const IntegralBoundary<D>* integral() const { return integral_.get(); }   // null unless boundary: integral
    IntegralBoundary<D>* integral() { return integral_.get(); }   // a restart sets its transport state

    // Variable resolution (system/refinementDict): switches to the variable-h force model
    // (physics/ForceEvaluationVariableH.h) and builds the adapt step; call once, before the first
    // prepareStep. baseMass: the nominal mass of a level-0 particle. A uniform case never calls it.
    void enableRefinement(const RefinementSettings& settings, const Schemes& schemes, const ViscositySettings& viscosity,
                          Real baseMass);
    // Variable resolution next to walls: the wall particles' normals and distances
    // (constant/boundaryParticles.h5) give the adapt step the wall surface, so a particle next
    // to a wall splits only if its daughters keep clear of it (adaptivity/SplittingWallClearance.h).
    // Call after enableRefinement; dp: the lattice spacing.
    void setRefinementWalls(const BoundaryParticleData<D>& walls, Real dp);
    // Splits and coalesces at time t (after advance); nothing without enableRefinement. The
    // particle order changes; the next prepareStep re-sorts.
    AdaptCounts adapt(Real t);
    const ResolutionAdapter<D>* adapter() const { return adapter_.get(); }

    const StepTimings& timings() const { return t_; }
    Real mass() const;                                          // total mass, for conservation checks

    // Every Verlet step whose number is a multiple of this is a first-order step that
    // re-couples the leapfrog's two sub-sequences (DualSPHysics' VerletSteps default).
    static constexpr int verletResetInterval = 40;

private:
    void evaluate();
    void sortByCell();
    void excludeOutside();
    void advanceSymplectic(Real dt);
    void advanceVerlet(Real dt);

    ParticleSet<D> P_;
    PhysicsParameters<D> prm_;
    TaitEquationOfState eos_;
    TimeScheme scheme_;
    bool laminar_;
    Real maxCo_;
    DomainBox<D> domain_;
    std::unique_ptr<ForceModel<D>> model_;
    CellGrid<D> grid_;
    Real skin_;                          // cell size - kernel support

    std::vector<Real> p_, c_;            // pressure and sound speed at the last evaluation
    ForceResult<D> f_;                   // derivatives at the last evaluation
    std::vector<Vec<D>> xStart_, vStart_;  // state at the start of the step
    std::vector<Real> rhoStart_;
    std::vector<Vec<D>> vPrev_;          // Verlet: v at t^(n-1)
    std::vector<Real> rhoPrev_;          // Verlet: rho at t^(n-1)
    std::int64_t verletCounter_ = 0;
    Real maxSpeedAtSort_ = 0;

    std::vector<std::int64_t> excluded_;
    std::size_t lastExcluded_ = 0;
    std::vector<std::uint32_t> perm_;
    // Gather targets of the cell sort (one per element type), kept so sorting allocates nothing.
    std::vector<Vec<D>> scratchVec_;
    std::vector<Real> scratchReal_;
    std::vector<std::uint8_t> scratchType_;
    std::vector<std::int64_t> scratchId_;
    std::vector<std::int8_t> scratchLevel_;
    StepTimings t_;
    std::unique_ptr<LustBoundary<D>> lust_;   // boundary: lust only
    std::unique_ptr<IntegralBoundary<D>> integral_;   // boundary: integral only
    std::unique_ptr<ResolutionAdapter<D>> adapter_;   // variable resolution only
    Real gridH_ = 0;                     // the h the cell grid is sized for (>= the largest h)
    Real hMin_ = 0;                      // the smallest h (laminar time-step limit)
    void sizeGridForLargestH();
};

} // namespace sph
