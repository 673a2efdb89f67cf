#pragma once
// The shape of a closed-surface refinement region (RefinementRegions.h, kind "surface") as a
// plain grid: the signed distance to the surface (negative inside) sampled at the nodes of a
// regular grid over the surface's bounding box grown by `reach`. It is computed once at
// start-up by geometry/SurfaceRegionMask.h (CGAL's AABB tree and inside test) and handed to
// the adapt step as numbers, so adaptivity/ sees no file format and no CGAL.
//
// signedDistance(x) interpolates the nodes multilinearly. The exact signed distance is
// 1-Lipschitz, so the interpolated value differs from it by at most the distance from x to the
// farthest node of its cell, sqrt(D) * spacing (in practice far less on smooth parts of the
// surface: tests/adaptivity/SurfaceRegionTest.cpp measures it). A point outside the grid is
// more than `reach` from the bounding box, hence more than reach outside the surface: it
// returns +infinity.

#include "adaptivity/MultilinearInterpolation.h"
#include "core/Vec.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace sph {

struct RegionMask {
    int dimension = 3;
    std::array<double, 3> origin{0, 0, 0};   // node (0, 0, 0)
    double spacing = 0;
    std::array<int, 3> count{1, 1, 1};       // nodes per axis (1 on unused axes)
    double reach = 0;                         // the grid covers the bounding box grown by this
    std::vector<float> distance;              // node (i, j, k) at i + count0 (j + count1 k)

    std::size_t nodes() const { return std::size_t(count[0]) * std::size_t(count[1]) * std::size_t(count[2]); }

    template <int D>
    Real signedDistance(const Vec<D>& x) const {
        int c[3] = {0, 0, 0};
        Real w[3] = {0, 0, 0};
        for (int a = 0; a < D; ++a) {
            const Real u = (x[a] - origin[a]) / spacing;
            if (!(u >= 0 && u <= count[a] - 1)) return std::numeric_limits<Real>::infinity();
            c[a] = std::min(int(std::floor(u)), std::max(count[a] - 2, 0));
            w[a] = count[a] > 1 ? u - c[a] : 0;
        }
        return interpolateMultilinear<D>(distance.data(), count.data(), c, w);
    }
};

} // namespace sph
