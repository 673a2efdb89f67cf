#pragma once
// Walls made of fixed particles on the case lattice. A wall knows which lattice points are
// its particles and on which side of it fluid may be (its fluidSide region: the inside of a
// tank, the outside of an obstacle). Box walls are implemented here; surface walls
// (CGAL, from constant/triSurface) are meant to be further implementations.

#include "core/Settings.h"
#include "geometry/Lattice.h"
#include "geometry/Region.h"

#include <string>
#include <vector>

namespace sph::geometry {

template <int D>
class WallGeometry {
public:
    virtual ~WallGeometry() = default;
    // Appends the lattice indices of this wall's particles, nLayers thick, to out.
    virtual void generate(const Lattice<D>& lattice, int nLayers,
                          std::vector<Index<D>>& out) const = 0;
    // Where fluid may lie as far as this wall is concerned.
    virtual const Region<D>& fluidSide() const = 0;
    // The point the case lattice is anchored to when this is the first wall.
    virtual Vec<D> anchor() const = 0;
    // The wall surface nearest to x, for a point x on this wall's solid side (a wall particle):
    // the unit normal pointing from the solid into the fluid and the distance d >= 0 from x
    // to that surface along the normal (x + d n lies on the surface's plane). Returns false
    // when x is not in this wall's solid (another wall's particle away from this wall).
    virtual bool nearestSurface(const Vec<D>& x, Vec<D>& normal, Real& distance) const = 0;
};

// Face bit of BoxFace (core/Settings.h) for axis k, side 0 = min, 1 = max.
inline unsigned boxFaceBit(int axis, int side) { return 1u << (2 * axis + side); }

// The lattice indices of the wall particles of a box tank with inner faces min..max: every
// lattice point within nLayers*dp outside the inner box (corners filled), except the slab of
// each open face; side walls stop at the inner box's extent on an open side. Axis 0 fastest.
template <int D>
void boxWallIndices(const Lattice<D>& lattice, const Vec<D>& min, const Vec<D>& max,
                    unsigned openFaces, int nLayers, std::vector<Index<D>>& out) {
    Index<D> innerLo, innerHi, lo, hi;
    for (int k = 0; k < D; ++k) {
        const IndexRange r = lattice.inside(k, min[k], max[k]);
        innerLo[k] = r.lo;
        innerHi[k] = r.hi;
        lo[k] = (openFaces & boxFaceBit(k, 0)) ? r.lo : r.lo - nLayers;
        hi[k] = (openFaces & boxFaceBit(k, 1)) ? r.hi : r.hi + nLayers;
    }
    forEachIndex<D>(lo, hi, [&](const Index<D>& i) {
        bool inner = true;
        for (int k = 0; k < D; ++k)
            if (i[k] < innerLo[k] || i[k] > innerHi[k]) inner = false;
        if (!inner) out.push_back(i);
    });
}

template <int D>
class BoxWall final : public WallGeometry<D> {
public:
    BoxWall(const Vec<D>& min, const Vec<D>& max, unsigned openFaces, Real tol)
        : min_(min), max_(max), open_(openFaces), tol_(tol), inside_(min, max, tol) {}

    void generate(const Lattice<D>& lattice, int nLayers,
                  std::vector<Index<D>>& out) const override {
        boxWallIndices<D>(lattice, min_, max_, open_, nLayers, out);
    }
    // A face off the lattice is moved to the lattice plane its particles represent: half-way
    // between the last inner lattice point and the first wall particle (at most dp/2 away).
    // Without this a wall particle can sit on the given face (distance 0) with the fluid a
    // whole dp away, and the wall normals, the LUST stencil and the boundary elements would
    // describe another tank than the particles do (LUST then blew up in the SPHERIC 2 tank,
    // 3.22 m long at dp 0.04: density 1304 kg/m^3 at a far corner at t = 0.054 s).
    // The particle indices do not change (lattice.inside() of the moved faces is the same).
    void snapToLattice(const Lattice<D>& lattice) {
        for (int k = 0; k < D; ++k) {
            const IndexRange r = lattice.inside(k, min_[k], max_[k]);
            min_[k] = lattice.origin[k] + Real(r.lo) * lattice.dp;
            max_[k] = lattice.origin[k] + Real(r.hi + 1) * lattice.dp;
        }
        inside_ = BoxRegion<D>(min_, max_, tol_);
    }
    const Vec<D>& innerMin() const { return min_; }
    const Vec<D>& innerMax() const { return max_; }

    // Fluid may fill the inner box (also below an open face: never beyond the box).
    const Region<D>& fluidSide() const override { return inside_; }
    Vec<D> anchor() const override { return min_; }
    // Box tanks: the inner face whose plane is nearest among the faces x lies beyond (a
    // particle beside one face has one candidate; a corner or edge particle has two or three);
    // distances equal within the lattice tolerance go to the lowest axis, then the min face. The normal is that face's
    // inward normal (+e_k on the min face, -e_k on the max face), the distance the distance
    // to its plane (docs/preprocessing.md, "Wall normals").
    bool nearestSurface(const Vec<D>& x, Vec<D>& normal, Real& distance) const override {
        int best = -1, side = 0;
        Real d = 0;
        for (int k = 0; k < D; ++k) {
            const Real below = min_[k] - x[k], above = x[k] - max_[k];
            if (below >= 0 && (best < 0 || below < d - tol_)) best = k, side = 0, d = below;
            if (above >= 0 && (best < 0 || above < d - tol_)) best = k, side = 1, d = above;
        }
        if (best < 0) return false;
        normal = Vec<D>::zero();
        normal[best] = side == 0 ? Real(1) : Real(-1);
        distance = d;
        return true;
    }

private:
    Vec<D> min_, max_;
    unsigned open_;
    Real tol_;
    BoxRegion<D> inside_;
};

} // namespace sph::geometry
