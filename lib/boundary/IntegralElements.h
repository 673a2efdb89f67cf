#pragma once
// Boundary elements of the wall surfaces (segments in 2-D, triangles in 3-D), the input of
// the INTEGRAL (semi-analytical) wall condition. A plain structure of arrays: built by
// geometry/BoundaryElements.h, written and read by io/BoundaryElementsFile.h, consumed by
// boundary/IntegralGamma.h, which takes the raw arrays so that it needs neither.
//
// Conventions (docs/notes interfaces item 3): `normal` is the unit normal pointing from the
// solid INTO THE FLUID; `area` is the element's area (length in 2-D); `vertices` holds the
// element's D corners ordered so that
//   2-D: segment a -> b with normal = (b_y - a_y, -(b_x - a_x)) / |b - a|  (right of a -> b)
//   3-D: triangle a, b, c with normal = (b - a) x (c - a) / |...|
// `patch` indexes `patches` (the wall entry each element came from).

#include "core/Vec.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

template <int D>
struct BoundaryElementSet {
    std::vector<Vec<D>> centre;
    std::vector<Vec<D>> normal;
    std::vector<Real> area;
    std::vector<std::int32_t> patch;
    std::vector<std::array<Vec<D>, D>> vertices;
    std::vector<std::string> patches;

    std::size_t size() const { return centre.size(); }

    // Appends one element from its corners (normal and area derived from the corners);
    // degenerate (zero-area) elements are skipped and false is returned.
    bool add(const std::array<Vec<D>, D>& v, std::int32_t patchIndex);

    // Appends all elements of `o`, shifting its patch indices past ours.
    void append(const BoundaryElementSet& o);
};

template <int D>
inline bool BoundaryElementSet<D>::add(const std::array<Vec<D>, D>& v, std::int32_t patchIndex) {
    Vec<D> n = Vec<D>::zero();
    Real a = 0;
    if constexpr (D == 2) {
        const Vec<D> t = v[1] - v[0];
        a = norm(t);
        if (!(a > 0)) return false;
        n[0] = t[1] / a;
        n[1] = -t[0] / a;
    } else {
        const Vec<D> e1 = v[1] - v[0], e2 = v[2] - v[0];
        Vec<D> c;
        c[0] = e1[1] * e2[2] - e1[2] * e2[1];
        c[1] = e1[2] * e2[0] - e1[0] * e2[2];
        c[2] = e1[0] * e2[1] - e1[1] * e2[0];
        const Real len = norm(c);
        if (!(len > 0)) return false;
        n = c * (1 / len);
        a = Real(0.5) * len;
    }
    Vec<D> ctr = Vec<D>::zero();
    for (int k = 0; k < D; ++k) ctr += v[k];
    centre.push_back(ctr * (Real(1) / D));
    normal.push_back(n);
    area.push_back(a);
    patch.push_back(patchIndex);
    vertices.push_back(v);
    return true;
}

template <int D>
inline void BoundaryElementSet<D>::append(const BoundaryElementSet& o) {
    const auto shift = static_cast<std::int32_t>(patches.size());
    patches.insert(patches.end(), o.patches.begin(), o.patches.end());
    centre.insert(centre.end(), o.centre.begin(), o.centre.end());
    normal.insert(normal.end(), o.normal.begin(), o.normal.end());
    area.insert(area.end(), o.area.begin(), o.area.end());
    vertices.insert(vertices.end(), o.vertices.begin(), o.vertices.end());
    for (std::int32_t p : o.patch) patch.push_back(p + shift);
}

} // namespace sph
