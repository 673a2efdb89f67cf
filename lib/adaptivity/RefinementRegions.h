#pragma once
// The refinement regions of system/refinementDict at time t: boxes, each with a level and an
// optional prescribed motion (docs/variable-resolution.md). The box written in the dictionary
// is where the region is at t = 0; it moves rigidly by
//   linear:      d(t) = velocity t
//   sinusoidal:  d(t) = amplitude [sin(2 pi f t + phase) - sin(phase)].
// targetLevel(x, t, margin) is the highest level of the regions whose box, grown by margin on
// every side, contains x (0 outside all of them).

#include "core/Settings.h"
#include "core/Vec.h"

#include <vector>

namespace sph {

template <int D>
class RefinementRegions {
public:
    RefinementRegions() = default;
    explicit RefinementRegions(const std::vector<RefinementRegion>& regions);

    // The box of region k at time t.
    void boxAt(std::size_t k, Real t, Vec<D>& lo, Vec<D>& hi) const;
    int targetLevel(const Vec<D>& x, Real t, Real margin) const;
    std::size_t size() const { return regions_.size(); }

private:
    struct Region {
        Vec<D> lo, hi;
        int level;
        RegionMotion motion;
    };
    std::vector<Region> regions_;
};

} // namespace sph
