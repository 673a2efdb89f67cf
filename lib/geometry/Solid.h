#pragma once
// A solid: a closed region of space bounded by a surface, known through its signed distance
// (negative inside). Walls, fluid volumes and bodies given as surface files or primitives
// (docs/preprocessing.md, "Geometry") are all solids; the particle generator only asks these
// questions, so analytic primitives (exact) and triangulated surfaces (CGAL AABB tree, in
// geometry/MeshSolid.cpp) fill the lattice the same way. No CGAL in this header.

#include "geometry/Region.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph::geometry {

template <int D>
struct SurfacePoint {
    Real signedDistance = 0;   // < 0 inside the solid; |.| = Euclidean distance to the surface
    Vec<D> normal;             // unit normal of the nearest surface piece, out of the solid
    Real planeDistance = 0;    // distance from x to that piece's plane (line) along the normal
};

template <int D>
class Solid {
public:
    virtual ~Solid() = default;
    virtual SurfacePoint<D> nearest(const Vec<D>& x) const = 0;
    // Strictly inside (the default asks nearest(); meshes answer faster by ray casting).
    virtual bool inside(const Vec<D>& x) const { return nearest(x).signedDistance < 0; }
    virtual Bounds<D> bounds() const = 0;
    // Exact enclosed volume (area in 2-D) where known analytically, else < 0.
    virtual Real exactVolume() const { return -1; }
};

// Sphere (3-D) or circle (2-D).
template <int D>
class BallSolid final : public Solid<D> {
public:
    BallSolid(const Vec<D>& c, Real r) : c_(c), r_(r) {}
    SurfacePoint<D> nearest(const Vec<D>& x) const override {
        SurfacePoint<D> s;
        const Vec<D> d = x - c_;
        const Real l = norm(d);
        s.normal = Vec<D>::zero();
        if (l > 0) s.normal = d * (Real(1) / l);
        else s.normal[0] = 1;
        s.signedDistance = l - r_;
        s.planeDistance = std::abs(s.signedDistance);
        return s;
    }
    bool inside(const Vec<D>& x) const override { return norm2(x - c_) < r_ * r_; }
    Bounds<D> bounds() const override {
        Bounds<D> b;
        for (int k = 0; k < D; ++k) b.min[k] = c_[k] - r_, b.max[k] = c_[k] + r_;
        return b;
    }
    Real exactVolume() const override {
        return D == 3 ? Real(4) / 3 * M_PI * r_ * r_ * r_ : M_PI * r_ * r_;
    }

private:
    Vec<D> c_;
    Real r_;
};

// A solid axis-aligned box (an obstacle, a body, a fluid block). Inside, the nearest face is
// the one whose plane is nearest (equal distances: lowest axis, then the min face), as for
// box tanks (WallGeometry.h).
template <int D>
class BoxSolid final : public Solid<D> {
public:
    BoxSolid(const Vec<D>& min, const Vec<D>& max, Real tol) : min_(min), max_(max), tol_(tol) {}
    SurfacePoint<D> nearest(const Vec<D>& x) const override {
        SurfacePoint<D> s;
        s.normal = Vec<D>::zero();
        bool in = true;
        Real out2 = 0;
        int best = 0, side = 0;
        Real dbest = std::numeric_limits<Real>::infinity();
        for (int k = 0; k < D; ++k) {
            const Real below = min_[k] - x[k], above = x[k] - max_[k];
            if (below > 0 || above > 0) in = false;
            const Real o = std::max(below, above);
            if (o > 0) out2 += o * o;
            // Inside: the face with the smallest depth; outside: the largest excess.
            const Real depthBelow = -below, depthAbove = -above;
            if (depthBelow < dbest - tol_) dbest = depthBelow, best = k, side = 0;
            if (depthAbove < dbest - tol_) dbest = depthAbove, best = k, side = 1;
        }
        s.normal[best] = side == 0 ? Real(-1) : Real(1);
        if (in) {
            s.signedDistance = -dbest;
            s.planeDistance = dbest;
        } else {
            s.signedDistance = std::sqrt(out2);
            s.planeDistance = -dbest;
        }
        return s;
    }
    bool inside(const Vec<D>& x) const override {
        for (int k = 0; k < D; ++k)
            if (!(x[k] > min_[k] && x[k] < max_[k])) return false;
        return true;
    }
    Bounds<D> bounds() const override { return {min_, max_}; }
    Real exactVolume() const override {
        Real v = 1;
        for (int k = 0; k < D; ++k) v *= max_[k] - min_[k];
        return v;
    }

private:
    Vec<D> min_, max_;
    Real tol_;
};

// A closed circular cylinder from p1 to p2 (3-D).
class CylinderSolid final : public Solid<3> {
public:
    CylinderSolid(const Vec<3>& p1, const Vec<3>& p2, Real r) : p1_(p1), r_(r) {
        const Vec<3> a = p2 - p1;
        len_ = norm(a);
        axis_ = a * (Real(1) / len_);
    }
    SurfacePoint<3> nearest(const Vec<3>& x) const override {
        const Vec<3> d = x - p1_;
        const Real t = dot(d, axis_);
        Vec<3> radial = d - axis_ * t;
        const Real rho = norm(radial);
        Vec<3> er = rho > 0 ? radial * (Real(1) / rho) : perpendicular();
        const Real dr = rho - r_;                         // > 0 outside the mantle
        const Real da = std::max(-t, t - len_);           // > 0 beyond a cap
        const Vec<3> capNormal = t < len_ / 2 ? -axis_ : axis_;
        SurfacePoint<3> s;
        if (dr <= 0 && da <= 0) {   // inside: nearest of mantle and caps
            if (-dr <= -da) s.normal = er, s.planeDistance = -dr;
            else s.normal = capNormal, s.planeDistance = -da;
            s.signedDistance = -s.planeDistance;
        } else {
            const Real a = std::max(dr, Real(0)), b = std::max(da, Real(0));
            s.signedDistance = std::sqrt(a * a + b * b);
            if (dr >= da) s.normal = er, s.planeDistance = dr;
            else s.normal = capNormal, s.planeDistance = da;
        }
        return s;
    }
    bool inside(const Vec<3>& x) const override {
        const Vec<3> d = x - p1_;
        const Real t = dot(d, axis_);
        return t > 0 && t < len_ && norm2(d - axis_ * t) < r_ * r_;
    }
    Bounds<3> bounds() const override {
        Bounds<3> b;
        const Vec<3> p2 = p1_ + axis_ * len_;
        for (int k = 0; k < 3; ++k) {
            // The caps' extent along k: r sqrt(1 - axis_k^2).
            const Real e = r_ * std::sqrt(std::max(Real(0), 1 - axis_[k] * axis_[k]));
            b.min[k] = std::min(p1_[k], p2[k]) - e;
            b.max[k] = std::max(p1_[k], p2[k]) + e;
        }
        return b;
    }
    Real exactVolume() const override { return M_PI * r_ * r_ * len_; }

private:
    Vec<3> perpendicular() const {
        Vec<3> e = Vec<3>::zero();
        e[std::abs(axis_[0]) < 0.9 ? 0 : 1] = 1;
        e = e - axis_ * dot(e, axis_);
        return e * (Real(1) / norm(e));
    }
    Vec<3> p1_, axis_;
    Real len_ = 0, r_;
};

// Regions (Region.h) made of a solid: its inside, and the space at least `clearance` away
// from it (where fluid may lie next to a wall or body solid).
template <int D>
class InsideRegion final : public Region<D> {
public:
    explicit InsideRegion(const Solid<D>& s) : s_(s), b_(s.bounds()) {}
    bool contains(const Vec<D>& x) const override {
        for (int k = 0; k < D; ++k)
            if (!(x[k] > b_.min[k] && x[k] < b_.max[k])) return false;
        return s_.inside(x);
    }
    Bounds<D> bounds() const override { return b_; }

private:
    const Solid<D>& s_;
    Bounds<D> b_;
};

template <int D>
class ClearOfRegion final : public Region<D> {
public:
    ClearOfRegion(const Solid<D>& s, Real clearance) : s_(s), c_(clearance), b_(s.bounds()) {
        for (int k = 0; k < D; ++k) b_.min[k] -= c_, b_.max[k] += c_;
    }
    bool contains(const Vec<D>& x) const override {
        for (int k = 0; k < D; ++k)
            if (!(x[k] > b_.min[k] && x[k] < b_.max[k])) return true;   // far away: clear
        return s_.nearest(x).signedDistance >= c_;
    }
    Bounds<D> bounds() const override { return Bounds<D>::everything(); }

private:
    const Solid<D>& s_;
    Real c_;
    Bounds<D> b_;
};

} // namespace sph::geometry
