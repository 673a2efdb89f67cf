#pragma once
// The refinement regions of system/refinementDict at time t (docs/variable-resolution.md):
//  - box: a box with a level and an optional prescribed motion. The box written in the
//    dictionary is where the region is at t = 0; it moves rigidly by
//      linear:      d(t) = velocity t
//      sinusoidal:  d(t) = amplitude [sin(2 pi f t + phase) - sin(phase)];
//  - distanceTo: every point within `distance` of the surface of a wall patch (snappyHexMesh's
//    refinementRegions mode distance). The surface is a cloud of surface points, one per
//    particle of the patch, s_i = x_i + o_i with x_i the particle's CURRENT position and o_i its
//    offset to the surface it stands for (a wall particle: d_w n_w from
//    constant/boundaryParticles.h5; zero where none is known, i.e. the particle centres). The
//    cloud is rebuilt from the particles by updateSurfaces() at every adapt pass, so a region
//    around particles that move (a body: below) follows them. The distance
//    to the cloud overestimates the distance to a flat surface sampled at spacing dp by at most
//    sqrt(r^2 + dp^2/4) - r (dp^2/(8 r) at distance r: 0.17 mm for r = 0.3 m, dp = 0.02 m).
//  - freeSurface: every point within `band` of a free-surface particle (a fluid particle whose
//    divergence of position is below 0.83 D, FreeSurfaceDetection.h), detected from the current
//    particles at every adapt pass; the same point-cloud distance as distanceTo, with the band
//    as distance.
//  - distanceTo a body: as a wall patch, the cloud being the body's particles (ids
//    [first, first + count) of the state string bodyPatches) at their current positions, and
//    the reach grown by surfaceGap (dp/2: the body surface lies about dp/2 beyond the centres of
//    its outer particles), so the region moves and turns with the body once bodies move.
//  - surface: the inside of a closed surface (3-D, a file from constant/triSurface) or of a
//    polygon (2-D), grown outward by `distance` (snappyHexMesh's refinementRegions mode
//    inside; with distance also mode distance outside): signed distance <= distance, read from
//    the grid RegionMask.h built at start-up (around the surface as placed at t = 0 by the
//    region's scale / rotate / translate), optionally moved rigidly from there by a motion as
//    a box.
// targetLevel(x, t, margin) is the highest level of the regions that contain x once every
// region is grown by margin on every side (0 outside all of them).

#include "adaptivity/RegionMask.h"
#include "core/ParticleSet.h"
#include "core/Settings.h"
#include "core/Vec.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace sph {

template <int D>
class RefinementRegions {
public:
    RefinementRegions() = default;
    explicit RefinementRegions(const std::vector<RefinementRegion>& regions);

    // The box of region k at time t (box regions only).
    void boxAt(std::size_t k, Real t, Vec<D>& lo, Vec<D>& hi) const;
    // The rigid displacement of region k's motion at time t (zero without a motion).
    Vec<D> displacement(std::size_t k, Real t) const;
    // The largest distance + margin a surface region's grid answers (RegionMask::reach minus
    // the region's distance; +infinity without surface regions), for the adapter's check.
    Real largestSurfaceMargin() const;
    int targetLevel(const Vec<D>& x, Real t, Real margin) const;
    std::size_t size() const { return regions_.size(); }
    bool hasSurfaces() const { return !surfaceRegions_.empty(); }

    // Surface offsets o_i by particle id (ids without an entry, or an empty table, get zero).
    void setSurfaceOffsets(std::vector<Vec<D>> offsetById) { offsetById_ = std::move(offsetById); }
    // Rebuilds the surface-point clouds of the distanceTo regions from the particles' current
    // positions; maxMargin: the largest margin targetLevel will be asked with.
    void updateSurfaces(const ParticleSet<D>& P, Real maxMargin);
    // The surface points of region k (distanceTo regions; empty for a box), for tests and logs.
    const std::vector<Vec<D>>& surfacePoints(std::size_t k) const;

private:
    struct Region {
        Vec<D> lo, hi;
        int level;
        RegionMotion motion;
        bool distanceTo = false;    // distanceTo or freeSurface: within `distance` of a point cloud
        bool freeSurface = false;   // the cloud: the free-surface particles (FreeSurfaceDetection.h)
        Real distance = 0;
        Real gap = 0;               // added to the reach (distanceTo a body: dp/2)
        std::shared_ptr<const RegionMask> mask;   // surface regions: inside = signed distance <= distance
        std::int64_t first = 0, count = 0;
        int surface = -1;   // index into surfaces_
    };
    // A surface-point cloud bucketed in cubes of side `cell` >= distance + maxMargin, so the
    // nearest point within reach lies in the 3^D buckets around x.
    struct Surface {
        std::vector<Vec<D>> points;
        Vec<D> lo{};
        Real cell = 1;
        int n[D] = {};
        std::vector<std::uint32_t> start, order;
    };
    bool nearSurface(const Surface& s, const Vec<D>& x, Real reach) const;

    std::vector<Region> regions_;
    std::vector<std::size_t> surfaceRegions_;
    std::vector<Surface> surfaces_;
    std::vector<Vec<D>> offsetById_;
};

} // namespace sph
