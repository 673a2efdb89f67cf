#include "adaptivity/RefinementRegions.h"

#include <cmath>
#include <numbers>

namespace sph {

template <int D>
RefinementRegions<D>::RefinementRegions(const std::vector<RefinementRegion>& regions) {
    for (const auto& r : regions) {
        Region g;
        for (int k = 0; k < D; ++k) {
            g.lo[k] = r.box.min[k];
            g.hi[k] = r.box.max[k];
        }
        g.level = r.level;
        g.motion = r.motion;
        regions_.push_back(g);
    }
}

template <int D>
void RefinementRegions<D>::boxAt(std::size_t k, Real t, Vec<D>& lo, Vec<D>& hi) const {
    const Region& g = regions_[k];
    Vec<D> d = Vec<D>::zero();
    if (g.motion.type == RegionMotionType::linear) {
        for (int a = 0; a < D; ++a) d[a] = g.motion.velocity[a] * t;
    } else if (g.motion.type == RegionMotionType::sinusoidal) {
        const Real s = std::sin(2 * std::numbers::pi * g.motion.frequency * t + g.motion.phase) - std::sin(g.motion.phase);
        for (int a = 0; a < D; ++a) d[a] = g.motion.amplitude[a] * s;
    }
    lo = g.lo + d;
    hi = g.hi + d;
}

template <int D>
int RefinementRegions<D>::targetLevel(const Vec<D>& x, Real t, Real margin) const {
    int level = 0;
    for (std::size_t k = 0; k < regions_.size(); ++k) {
        if (regions_[k].level <= level) continue;
        Vec<D> lo, hi;
        boxAt(k, t, lo, hi);
        bool inside = true;
        for (int a = 0; a < D; ++a) inside = inside && x[a] >= lo[a] - margin && x[a] <= hi[a] + margin;
        if (inside) level = regions_[k].level;
    }
    return level;
}

template class RefinementRegions<2>;
template class RefinementRegions<3>;

} // namespace sph
