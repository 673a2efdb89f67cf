#include "adaptivity/RefinementRegions.h"

#include "adaptivity/FreeSurfaceDetection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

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
        if (r.kind == "distanceTo" || r.kind == "freeSurface") {
            g.distanceTo = true;
            g.freeSurface = r.kind == "freeSurface";
            g.distance = r.distance;
            g.first = r.targetFirst;
            g.count = r.targetCount;
            g.gap = r.surfaceGap;
            g.surface = int(surfaces_.size());
            surfaces_.emplace_back();
            surfaceRegions_.push_back(regions_.size());
        }
        if (r.kind == "surface") {
            // the grid is built by the solver set-up (geometry/SurfaceRegionMask.h): a region
            // without one is a wiring error, not a user error
            if (!r.mask || r.mask->dimension != D || r.mask->distance.size() != r.mask->nodes() || r.mask->nodes() == 0)
                throw std::invalid_argument("RefinementRegions: surface region '" + r.name +
                                            "' has no signed-distance grid of dimension " + std::to_string(D));
            g.mask = r.mask;
            g.distance = r.distance;
        }
        regions_.push_back(g);
    }
}

template <int D>
Vec<D> RefinementRegions<D>::displacement(std::size_t k, Real t) const {
    const Region& g = regions_[k];
    Vec<D> d = Vec<D>::zero();
    if (g.motion.type == RegionMotionType::linear) {
        for (int a = 0; a < D; ++a) d[a] = g.motion.velocity[a] * t;
    } else if (g.motion.type == RegionMotionType::sinusoidal) {
        const Real s = std::sin(2 * std::numbers::pi * g.motion.frequency * t + g.motion.phase) - std::sin(g.motion.phase);
        for (int a = 0; a < D; ++a) d[a] = g.motion.amplitude[a] * s;
    }
    return d;
}

template <int D>
void RefinementRegions<D>::boxAt(std::size_t k, Real t, Vec<D>& lo, Vec<D>& hi) const {
    const Vec<D> d = displacement(k, t);
    lo = regions_[k].lo + d;
    hi = regions_[k].hi + d;
}

template <int D>
Real RefinementRegions<D>::largestSurfaceMargin() const {
    Real m = std::numeric_limits<Real>::infinity();
    for (const Region& g : regions_)
        if (g.mask) m = std::min(m, Real(g.mask->reach) - g.distance);
    return m;
}

template <int D>
const std::vector<Vec<D>>& RefinementRegions<D>::surfacePoints(std::size_t k) const {
    static const std::vector<Vec<D>> none;
    return regions_[k].distanceTo ? surfaces_[regions_[k].surface].points : none;
}

template <int D>
void RefinementRegions<D>::updateSurfaces(const ParticleSet<D>& P, Real maxMargin) {
    std::vector<Vec<D>> freeSurface;
    bool detected = false;
    for (std::size_t k : surfaceRegions_) {
        const Region& g = regions_[k];
        Surface& s = surfaces_[g.surface];
        s.points.clear();
        if (g.freeSurface) {   // the free-surface particles, detected once per pass for all such regions
            if (!detected) freeSurface = freeSurfaceParticles(P);
            detected = true;
            s.points = freeSurface;
        }
        for (std::size_t i = 0; i < P.size() && !g.freeSurface; ++i) {
            const std::int64_t id = P.id[i];
            if (id < g.first || id >= g.first + g.count) continue;
            Vec<D> x = P.x[i];
            if (id >= 0 && std::size_t(id) < offsetById_.size()) x = x + offsetById_[std::size_t(id)];
            s.points.push_back(x);
        }
        // (targetLevel only asks whether some point is within reach: the memory order of the
        // points, which follows P's, does not change any result.)
        s.cell = std::max(g.distance + g.gap + maxMargin, Real(1e-9));
        Vec<D> lo, hi;
        for (int a = 0; a < D; ++a) {
            lo[a] = 1e300;
            hi[a] = -1e300;
        }
        for (const auto& p : s.points)
            for (int a = 0; a < D; ++a) {
                lo[a] = std::min(lo[a], p[a]);
                hi[a] = std::max(hi[a], p[a]);
            }
        // buckets of at least distance + margin, coarsened if a tiny distance over a large
        // patch would ask for more than 2^22 of them (the result does not depend on the size)
        auto count = [&] {
            double c = 1;
            for (int a = 0; a < D; ++a) c *= s.points.empty() ? 1 : std::floor((hi[a] - lo[a]) / s.cell) + 1;
            return c;
        };
        while (count() > double(1 << 22)) s.cell *= 2;
        std::size_t nb = 1;
        for (int a = 0; a < D; ++a) {
            s.lo[a] = s.points.empty() ? 0 : lo[a];
            s.n[a] = s.points.empty() ? 1 : int(std::floor((hi[a] - lo[a]) / s.cell)) + 1;
            nb *= std::size_t(s.n[a]);
        }
        auto bucket = [&](const Vec<D>& p) {
            std::size_t b = 0;
            for (int a = D - 1; a >= 0; --a) {
                const int c = std::clamp(int(std::floor((p[a] - s.lo[a]) / s.cell)), 0, s.n[a] - 1);
                b = b * std::size_t(s.n[a]) + std::size_t(c);
            }
            return b;
        };
        s.start.assign(nb + 1, 0);
        for (const auto& p : s.points) ++s.start[bucket(p) + 1];
        for (std::size_t b = 0; b < nb; ++b) s.start[b + 1] += s.start[b];
        s.order.resize(s.points.size());
        std::vector<std::uint32_t> fill(s.start.begin(), s.start.end() - 1);
        for (std::size_t w = 0; w < s.points.size(); ++w) s.order[fill[bucket(s.points[w])]++] = std::uint32_t(w);
    }
}

template <int D>
bool RefinementRegions<D>::nearSurface(const Surface& s, const Vec<D>& x, Real reach) const {
    if (s.points.empty()) return false;
    int c[D];
    for (int a = 0; a < D; ++a) {
        c[a] = int(std::floor((x[a] - s.lo[a]) / s.cell));
        if (c[a] < -1 || c[a] > s.n[a]) return false;   // farther than one cell from every point
    }
    const Real r2 = reach * reach;
    int o[D];
    for (int a = 0; a < D; ++a) o[a] = -1;
    while (true) {
        std::size_t b = 0;
        bool valid = true;
        for (int a = D - 1; a >= 0; --a) {
            const int ca = c[a] + o[a];
            if (ca < 0 || ca >= s.n[a]) valid = false;
            b = b * std::size_t(s.n[a]) + std::size_t(std::max(ca, 0));
        }
        if (valid)
            for (std::uint32_t q = s.start[b]; q < s.start[b + 1]; ++q)
                if (norm2(s.points[s.order[q]] - x) <= r2) return true;
        int a = 0;
        while (a < D && ++o[a] > 1) o[a++] = -1;
        if (a == D) return false;
    }
}

template <int D>
int RefinementRegions<D>::targetLevel(const Vec<D>& x, Real t, Real margin) const {
    int level = 0;
    for (std::size_t k = 0; k < regions_.size(); ++k) {
        const Region& g = regions_[k];
        if (g.level <= level) continue;
        bool inside = true;
        if (g.mask) {
            inside = g.mask->template signedDistance<D>(x - displacement(k, t)) <= g.distance + margin;
        } else if (g.distanceTo) {
            inside = nearSurface(surfaces_[g.surface], x, g.distance + g.gap + margin);
        } else {
            Vec<D> lo, hi;
            boxAt(k, t, lo, hi);
            for (int a = 0; a < D; ++a) inside = inside && x[a] >= lo[a] - margin && x[a] <= hi[a] + margin;
        }
        if (inside) level = g.level;
    }
    return level;
}

template class RefinementRegions<2>;
template class RefinementRegions<3>;

} // namespace sph
