#pragma once
// Regions of space used to fill a case with particles. A Region answers one question,
// contains(x), and gives a bounding box to limit the lattice loops (a side may be infinite).
// Box regions are implemented here; closed triangulated surfaces (CGAL, STL/OBJ/OFF) will be
// further implementations of the same interface, so fluid filling does not change.
//
// No file formats here: geometry/ works on the typed settings of core/Settings.h.

#include "core/Config.h"
#include "core/Vec.h"

#include <algorithm>
#include <limits>
#include <memory>
#include <vector>

namespace sph::geometry {

template <int D>
struct Bounds {
    Vec<D> min;
    Vec<D> max;

    static Bounds everything() {
        Bounds b;
        for (int k = 0; k < D; ++k) {
            b.min[k] = -std::numeric_limits<Real>::infinity();
            b.max[k] = std::numeric_limits<Real>::infinity();
        }
        return b;
    }
    bool empty() const {
        for (int k = 0; k < D; ++k)
            if (!(min[k] < max[k])) return true;
        return false;
    }
    bool bounded() const {
        for (int k = 0; k < D; ++k)
            if (!std::isfinite(min[k]) || !std::isfinite(max[k])) return false;
        return true;
    }
    Bounds intersect(const Bounds& o) const {
        Bounds b;
        for (int k = 0; k < D; ++k) {
            b.min[k] = std::max(min[k], o.min[k]);
            b.max[k] = std::min(max[k], o.max[k]);
        }
        return b;
    }
};

template <int D>
class Region {
public:
    virtual ~Region() = default;
    // True for points strictly inside; points on the boundary (within the region's
    // tolerance) are outside, so a lattice point on a face is never filled twice.
    virtual bool contains(const Vec<D>& x) const = 0;
    virtual Bounds<D> bounds() const = 0;
};

// An axis-aligned box, open: min + tol < x < max - tol on every axis.
template <int D>
class BoxRegion final : public Region<D> {
public:
    BoxRegion(const Vec<D>& min, const Vec<D>& max, Real tol) : min_(min), max_(max), tol_(tol) {}
    bool contains(const Vec<D>& x) const override {
        for (int k = 0; k < D; ++k)
            if (!(x[k] > min_[k] + tol_ && x[k] < max_[k] - tol_)) return false;
        return true;
    }
    Bounds<D> bounds() const override { return {min_, max_}; }

private:
    Vec<D> min_, max_;
    Real tol_;
};

// Everything with coordinate `axis` below `level` (fillBelow).
template <int D>
class BelowLevelRegion final : public Region<D> {
public:
    BelowLevelRegion(int axis, Real level, Real tol) : axis_(axis), level_(level), tol_(tol) {}
    bool contains(const Vec<D>& x) const override { return x[axis_] < level_ - tol_; }
    Bounds<D> bounds() const override {
        Bounds<D> b = Bounds<D>::everything();
        b.max[axis_] = level_;
        return b;
    }

private:
    int axis_;
    Real level_;
    Real tol_;
};

// Points inside every one of the regions (not owned).
template <int D>
class IntersectionRegion final : public Region<D> {
public:
    explicit IntersectionRegion(std::vector<const Region<D>*> parts) : parts_(std::move(parts)) {}
    bool contains(const Vec<D>& x) const override {
        for (const Region<D>* r : parts_)
            if (!r->contains(x)) return false;
        return true;
    }
    Bounds<D> bounds() const override {
        Bounds<D> b = Bounds<D>::everything();
        for (const Region<D>* r : parts_) b = b.intersect(r->bounds());
        return b;
    }

private:
    std::vector<const Region<D>*> parts_;
};

} // namespace sph::geometry
