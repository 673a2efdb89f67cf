#pragma once
// Multilinear interpolation of values at the nodes of a regular lattice (bilinear in 2-D,
// trilinear in 3-D): the 2^D corners of the lattice cell whose lowest node has coordinates c,
// weighted by the fractions w in [0, 1] along each axis. Nodes are numbered axis 0 fastest,
// count[a] nodes along axis a; an axis with a single node (count 1) takes w = 0. Corners of zero
// weight are skipped, so an unset (infinite) node value beside the point does not spoil it.
// Used by the surface-region masks (RegionMask.h) and the graded smoothing length
// (SmoothingLengthGrading.h).

#include "core/Config.h"

#include <algorithm>
#include <cstddef>

namespace sph {

template <int D, class T>
inline Real interpolateMultilinear(const T* values, const int* count, const int* c, const Real* w) {
    Real s = 0;
    for (int corner = 0; corner < (1 << D); ++corner) {
        Real weight = 1;
        std::size_t idx = 0, stride = 1;
        for (int a = 0; a < D; ++a) {
            const int bit = (corner >> a) & 1;
            weight *= bit ? w[a] : 1 - w[a];
            idx += std::size_t(std::min(c[a] + bit, count[a] - 1)) * stride;
            stride *= std::size_t(count[a]);
        }
        if (weight != 0) s += weight * Real(values[idx]);
    }
    return s;
}

} // namespace sph
