#pragma once
// The points of the 7-point Gauss rule on one wall triangle (boundary/IntegralTriangleQuadrature.h),
// computed once: the walls do not move, so the boundary pass keeps them per element
// (IntegralBoundary.cpp) and an evaluation of the rule needs no barycentric arithmetic. A
// structure of arrays of 8 lanes: the rule's 7 points in the order of wIntegralTriangleGauss7N
// (centroid, orbit 1, orbit 2) and the centroid again in lane 7 (computed, never summed), so
// that the 8 distances and kernel polynomials fill one vector register (AVX-512; two of AVX2):
// wIntegralTriangleGauss7Points. The points are the same expressions as the rule's own, so the
// two agree to round-off of the point arithmetic
// (IntegralTriangleQuadrature.PrecomputedPointsMatchRule). Kept apart from the rule so that the
// boundary pass's header does not pull in <experimental/simd>.

#include "core/Vec.h"

namespace sph::integral {

constexpr int kGaussLanes = 8;

struct TriangleGaussPoints {
    alignas(64) Real x[kGaussLanes];
    Real y[kGaussLanes], z[kGaussLanes];
};

inline TriangleGaussPoints triangleGaussPoints(const Vec3& a, const Vec3& b, const Vec3& c) {
    // barycentric coordinates of the rule's points (Dunavant 1985, p = 5; as wIntegralTriangleGauss7N)
    constexpr Real a1 = Real(0.059715871789769820), b1 = Real(0.470142064105115090);
    constexpr Real a2 = Real(0.797426985353087322), b2 = Real(0.101286507323456339);
    const Real third = Real(1) / 3;
    const Real bary[kGaussLanes][3] = {{third, third, third}, {a1, b1, b1}, {b1, a1, b1}, {b1, b1, a1},
                                       {a2, b2, b2},          {b2, a2, b2}, {b2, b2, a2}, {third, third, third}};
    TriangleGaussPoints g;
    for (int l = 0; l < kGaussLanes; ++l) {
        const Vec3 p = a * bary[l][0] + b * bary[l][1] + c * bary[l][2];
        g.x[l] = p[0];
        g.y[l] = p[1];
        g.z[l] = p[2];
    }
    return g;
}

} // namespace sph::integral
