#pragma once
// Walls made of solids (geometry/Solid.h): obstacles given as surface files or primitives.
// The wall particles are the lattice points inside the solid within nLayers dp of its
// surface (the kernel support needs that many layers behind the surface); fluid may lie
// where the signed distance is at least dp/2 (lattice tolerance allowed). The lattice points
// in between (outside the surface, but closer than dp/2) are wall particles too, with
// distance 0: left empty they would be a hole of up to dp/2 in every kernel support next to
// a surface that does not fit the lattice (about 20 % of the kernel sum:
// tests/geometry/SurfaceGeometryTest.cpp, wallLayersCompleteAroundSphere).
//
// OpenLineWall: a 2-D open polyline (a wall line): its solid side is the left of the direction
// of travel (the outward normal (dy, -dx) of every segment points into the fluid). Its
// particles lie in a band nLayers dp deep on the solid side; fluid may lie anywhere at least
// dp/2 from the line except in that band (a thin wall, not a half plane). As for solids, the
// lattice points less than dp/2 on the fluid side are wall particles (distance 0).

#include "geometry/Solid.h"
#include "geometry/WallGeometry.h"

#include <memory>

namespace sph::geometry {

// The lattice points of `bounds` (grown by `grow`) for which keep(point) is true, axis 0 fastest.
template <int D, class Keep>
void latticePointsIn(const Lattice<D>& lattice, Bounds<D> b, Real grow, Keep&& keep,
                     std::vector<Index<D>>& out) {
    Index<D> lo, hi;
    for (int k = 0; k < D; ++k) {
        const IndexRange r = lattice.inside(k, b.min[k] - grow, b.max[k] + grow);
        lo[k] = r.lo;
        hi[k] = r.hi;
    }
    forEachIndex<D>(lo, hi, [&](const Index<D>& i) {
        if (keep(lattice.point(i))) out.push_back(i);
    });
}

template <int D>
class SolidWall final : public WallGeometry<D> {
public:
    SolidWall(std::shared_ptr<const Solid<D>> solid, Real dp, Real tol)
        : solid_(std::move(solid)), tol_(tol), half_(dp / 2 - tol), clear_(*solid_, dp / 2 - tol) {}
    void generate(const Lattice<D>& lattice, int nLayers, std::vector<Index<D>>& out) const override {
        const Real depth = nLayers * lattice.dp + tol_;
        latticePointsIn<D>(lattice, solid_->bounds(), lattice.dp / 2, [&](const Vec<D>& x) {
            const Real sd = solid_->nearest(x).signedDistance;
            return sd < half_ && sd > -depth;
        }, out);
    }
    const Region<D>& fluidSide() const override { return clear_; }
    Vec<D> anchor() const override { return solid_->bounds().min; }
    bool nearestSurface(const Vec<D>& x, Vec<D>& normal, Real& distance) const override {
        const SurfacePoint<D> s = solid_->nearest(x);
        if (s.signedDistance >= half_) return false;
        normal = s.normal;
        distance = s.signedDistance > 0 ? Real(0) : s.planeDistance;
        return true;
    }
    const Solid<D>& solid() const { return *solid_; }

private:
    std::shared_ptr<const Solid<D>> solid_;
    Real tol_, half_;
    ClearOfRegion<D> clear_;
};

// An open 2-D line; `line` is a solid-like distance whose sign is negative on the left.
class OpenLineWall final : public WallGeometry<2> {
public:
    OpenLineWall(std::shared_ptr<const Solid<2>> line, Real dp, int nLayers, Real tol)
        : line_(std::move(line)), side_(*line_, dp, nLayers, tol), tol_(tol) {}
    void generate(const Lattice<2>& lattice, int nLayers, std::vector<Index<2>>& out) const override {
        const Real depth = nLayers * lattice.dp + tol_;
        latticePointsIn<2>(lattice, line_->bounds(), depth, [&](const Vec<2>& x) {
            const Real sd = line_->nearest(x).signedDistance;
            return sd < side_.half && sd > -depth;
        }, out);
    }
    const Region<2>& fluidSide() const override { return side_; }
    Vec<2> anchor() const override { return line_->bounds().min; }
    bool nearestSurface(const Vec<2>& x, Vec<2>& normal, Real& distance) const override {
        const SurfacePoint<2> s = line_->nearest(x);
        if (s.signedDistance >= side_.half || s.signedDistance < -(side_.depth + tol_)) return false;
        normal = s.normal;
        distance = s.signedDistance > 0 ? Real(0) : s.planeDistance;
        return true;
    }

private:
    struct Side final : Region<2> {
        Side(const Solid<2>& l, Real dp, int nLayers, Real tol)
            : line(l), half(dp / 2 - tol), depth(nLayers * dp + dp / 2), b(l.bounds()) {
            for (int k = 0; k < 2; ++k) b.min[k] -= depth, b.max[k] += depth;
        }
        bool contains(const Vec<2>& x) const override {
            for (int k = 0; k < 2; ++k)
                if (!(x[k] > b.min[k] && x[k] < b.max[k])) return true;
            const Real sd = line.nearest(x).signedDistance;
            return sd >= half || sd <= -depth;
        }
        Bounds<2> bounds() const override { return Bounds<2>::everything(); }
        const Solid<2>& line;
        Real half, depth;
        Bounds<2> b;
    };
    std::shared_ptr<const Solid<2>> line_;
    Side side_;
    Real tol_;
};

} // namespace sph::geometry
