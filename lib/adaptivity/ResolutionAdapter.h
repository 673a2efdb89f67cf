#pragma once
// The adapt step of a variable-resolution run (docs/variable-resolution.md): after each time
// step, every fluid particle compares its level with the target level of the refinement
// regions at its position,
//   level < target(x, t, 0)               -> split (ParticleSplitting.h), one level per call;
//   level > target(x, t, hysteresisMargin) -> candidate for coalescing (ParticleCoalescing.h),
// so a particle splits as soon as it enters a region but coalesces only once it is more than
// hysteresisMargin outside every region of its level: a particle oscillating across a region
// edge by less than the margin does not split and merge back and forth. The margin is one
// kernel support of the base resolution (2 h0 for the Wendland kernel).
// Next to a wall a mother splits only if its daughters keep the wall clearance of
// SplittingWallClearance.h (setWalls; without it there is no wall test).
// New ids are one above the largest id in the set or among the excluded particles, recomputed
// at each call, so a restarted run numbers its particles as the uninterrupted one.

#include "adaptivity/ParticleCoalescing.h"
#include "adaptivity/ParticleSplitting.h"
#include "adaptivity/RefinementRegions.h"
#include "adaptivity/SmoothingLengthGrading.h"
#include "adaptivity/SmoothingLengthRelaxation.h"
#include "boundary/WallDistanceField.h"
#include "core/ParticleSet.h"
#include "core/Settings.h"

#include <cstdint>
#include <vector>

namespace sph {

struct AdaptCounts {
    std::size_t splits = 0;   // mothers split
    std::size_t merges = 0;   // pairs merged
    std::size_t heldAtWall = 0;   // mothers not split because a daughter would be too near a wall
};

template <int D>
class ResolutionAdapter {
public:
    // h0, support0: base smoothing length and kernel support; baseMass: nominal level-0 mass.
    ResolutionAdapter(const RefinementSettings& settings, KernelType kernel, Real h0, Real support0, Real baseMass);

    // One adapt pass at time t. excludedIds: ids no longer in P that must not be reused.
    AdaptCounts adapt(ParticleSet<D>& P, Real t, const std::vector<std::int64_t>& excludedIds);

    // The wall surface for the clearance test at splitting (SplittingWallClearance.h) and for
    // the surface points of distanceTo regions (RefinementRegions.h): the wall particles' ids,
    // positions, unit normals into the fluid and distances to the surface they stand for
    // (core/BoundaryParticleData.h), the lattice spacing dp0 and the box to cover (the domain).
    // Call once; without it (or with no wall particles) splitting ignores walls and distanceTo
    // regions measure from the wall particles' centres.
    void setWalls(const std::vector<std::int64_t>& wallId, const std::vector<Vec<D>>& wallX,
                  const std::vector<Vec<D>>& normal, const std::vector<Real>& distance, Real dp0, const Vec<D>& lo,
                  const Vec<D>& hi);
    const WallDistanceField<D>& wallDistance() const { return wall_; }
    // The clearance c_L a daughter of level L keeps from a wall (0 without setWalls).
    Real wallClearance(int level) const;

    const SplittingPlan& plan() const { return plan_; }
    Real hysteresisMargin() const { return margin_; }
    int maxLevel() const { return maxLevel_; }
    const RefinementRegions<D>& regions() const { return regions_; }
    // Particle count per level 0..maxLevel (fluid), for the log.
    std::vector<std::size_t> levelCounts(const ParticleSet<D>& P) const;

    // smoothingLength: {relax: true}: after each step of length dt the split and merged
    // particles' h relaxes (tau in h0/c0, default kSmoothingLengthRelaxation, SmoothingLengthRelaxation.h)
    // towards the graded volume h (SmoothingLengthGrading.h). Mass and positions are untouched;
    // the target is a function of the state, so a restart is bit-identical.
    bool relaxesSmoothingLengths() const { return relaxH_; }
    Real smoothingLengthGradient() const { return hGradient_; }
    void relaxSmoothingLengths(ParticleSet<D>& P, Real dt, Real c0) {
        if (!relaxH_) return;
        grading_.targets(P, h0_, baseMass_, hGradient_, hT_);
        relaxSmoothingLengthsTowards(P, hT_, dt, hTau_ * h0_ / c0, h0_);
    }

private:
    RefinementRegions<D> regions_;
    SplittingPlan plan_;
    CoalescingOptions coalescing_;
    bool coalesce_;
    int maxLevel_;
    Real margin_;
    std::vector<std::uint8_t> flag_;
    WallDistanceField<D> wall_;
    Real dp0_ = 0;
    bool relaxH_ = false;
    Real hGradient_ = kSmoothingLengthGradient;
    Real hTau_ = kSmoothingLengthRelaxation;   // in h0/c0
    Real h0_ = 0, baseMass_ = 0;
    SmoothingLengthGrading<D> grading_;
    std::vector<Real> hT_;
};

} // namespace sph
