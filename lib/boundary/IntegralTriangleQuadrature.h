#pragma once
// int_s W(|x - y|, h) dS(y) over a wall triangle s (eq. I-8: grad gamma_is = n_s times it) by
// a 7-point Gauss rule on the triangle, degree 5 (Radon 1948; the rule in Dunavant 1985,
// IJNME 21:1129, table for p = 5), for the elements where the closed form of
// IntegralTriangleClosedForm.h costs more than it buys: a small element (largest corner
// distance from its centre at most gaussMaxRadiusOverH h) whose centre is at least
// gaussMinDistanceOverRadius times that radius from the particle (the particle outside the
// sphere through its corners). There the integrand is smooth over the element (the kernel's
// support sphere cuts it at worst, where W is C3 for Wendland C2), and summed over a wall the
// rule is within 4.2e-5 of the closed form (relative to |grad gamma|) for h/dp 1.3 and 1.5,
// particles 0.1 dp to 1.5 dp from the wall, a box corner and the three kernels
// (tests/boundary/IntegralTriangleQuadratureTest.cpp). Seven kernel evaluations cost about a
// sixth of the closed form's three edge integrals (moment recursions, logarithms, atan2).
//
// Used only for grad gamma between anchor evaluations (IntegralBoundary.cpp): gamma itself is
// taken in closed form on the anchors, exactly, and the elements next to the particle always
// in closed form. The boundary pass takes the rule on points computed once per element
// (IntegralGaussPoints.h, wIntegralTriangleGauss7Points: all 7 points in one vector register).

#include "boundary/IntegralGaussPoints.h"
#include "boundary/IntegralKernel.h"
#include "core/Vec.h"

#include <cmath>
#if !defined(__CUDACC__) && __has_include(<experimental/simd>)
// (g++ 12's _mm512_sqrt_pd, reached through it, trips a false -Wuninitialized: GCC bug 105593)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <experimental/simd>
#pragma GCC diagnostic pop
#define SPH_GAUSS7_SIMD 1
#endif

namespace sph {

namespace integral {

// The rule's limits of use (see above). sphPreProcess's wall triangles have edges of at most
// dp (box faces: legs dp/sqrt(2), radius 0.53 dp; surfaces: up to 0.67 dp), so the radius
// condition holds from h/dp 1.1 up.
constexpr Real gaussMaxRadiusOverH = Real(0.6);
constexpr Real gaussMinDistanceOverRadius = Real(1);

// W(r) from the first N coefficients of each piece (the others must be zero: N at least
// polynomialCount(K.w, K.nPieces)); N fixed at compile time so that Horner's loop unrolls.
template <int N>
SPH_HOST_DEVICE inline Real kernelW(const IntegralKernel<3>& K, Real r) {
    const Real q = r * K.invH;
    if (q >= K.qR) return 0;
    const Real* c = K.w[K.piece(q)];
    Real s = c[N - 1];
    for (int j = N - 2; j >= 0; --j) s = s * q + c[j];
    return s;
}

// The 7-point rule with N coefficients of W (see kernelW).
template <int N>
SPH_HOST_DEVICE inline Real wIntegralTriangleGauss7N(const IntegralKernel<3>& K, const Vec3& x, const Vec3& a,
                                                    const Vec3& b, const Vec3& c, Real area) {
    // barycentric weights of the two orbits of three points, and the centroid
    constexpr Real w0 = Real(0.225);
    constexpr Real w1 = Real(0.132394152788506181), a1 = Real(0.059715871789769820), b1 = Real(0.470142064105115090);
    constexpr Real w2 = Real(0.125939180544827153), a2 = Real(0.797426985353087322), b2 = Real(0.101286507323456339);
    auto at = [&](Real la, Real lb, Real lc) { return kernelW<N>(K, norm(x - (a * la + b * lb + c * lc))); };
    const Real third = Real(1) / 3;
    Real s = w0 * at(third, third, third);
    s += w1 * (at(a1, b1, b1) + at(b1, a1, b1) + at(b1, b1, a1));
    s += w2 * (at(a2, b2, b2) + at(b2, a2, b2) + at(b2, b2, a2));
    return s * area;
}

// The rule's weighted sum of the lanes' W (IntegralGaussPoints.h), in the order and with the
// weights of wIntegralTriangleGauss7N.
SPH_HOST_DEVICE inline Real gauss7Sum(const Real* v, Real area) {
    constexpr Real w0 = Real(0.225), w1 = Real(0.132394152788506181), w2 = Real(0.125939180544827153);
    Real s = w0 * v[0];
    s += w1 * (v[1] + v[2] + v[3]);
    s += w2 * (v[4] + v[5] + v[6]);
    return s * area;
}

// int_s W dS by the rule on precomputed points, lane by lane through kernelW<N>.
template <int N>
SPH_HOST_DEVICE inline Real wIntegralGauss7PointsScalar(const IntegralKernel<3>& K, const Vec3& x,
                                                        const TriangleGaussPoints& g, Real area) {
    Real v[kGaussLanes];
    for (int l = 0; l < kGaussLanes; ++l) {
        const Real dx = x[0] - g.x[l], dy = x[1] - g.y[l], dz = x[2] - g.z[l];
        v[l] = kernelW<N>(K, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    return gauss7Sum(v, area);
}

// The same with N coefficients of W per piece (as kernelW) and NP pieces (K.nPieces) fixed at
// compile time, all lanes at once: W per lane as kernelW (piece k from knot[k] on, 0 from qR
// on), the pieces' polynomials evaluated on every lane and selected.
template <int N, int NP>
SPH_HOST_DEVICE inline Real wIntegralGauss7PointsN(const IntegralKernel<3>& K, const Vec3& x,
                                                   const TriangleGaussPoints& g, Real area) {
#ifdef SPH_GAUSS7_SIMD
    // std::experimental::simd: a vector square root; a plain loop over the lanes is not
    // vectorised by g++ (the scalar sqrt's errno branch: -fno-math-errno is not set)
    namespace stdx = std::experimental;
    using V = stdx::fixed_size_simd<Real, kGaussLanes>;
    const V dx = x[0] - V(g.x, stdx::vector_aligned), dy = x[1] - V(g.y, stdx::element_aligned),
            dz = x[2] - V(g.z, stdx::element_aligned);
    const V q = stdx::sqrt(dx * dx + dy * dy + dz * dz) * K.invH;
    V s = K.w[0][N - 1];
    for (int j = N - 2; j >= 0; --j) s = s * q + K.w[0][j];
    for (int k = 1; k < NP; ++k) {
        V sk = K.w[k][N - 1];
        for (int j = N - 2; j >= 0; --j) sk = sk * q + K.w[k][j];
        stdx::where(q >= K.knot[k], s) = sk;
    }
    stdx::where(q >= K.qR, s) = Real(0);
    alignas(64) Real v[kGaussLanes];
    s.copy_to(v, stdx::vector_aligned);
    return gauss7Sum(v, area);
#else
    return wIntegralGauss7PointsScalar<N>(K, x, g, area);
#endif
}

} // namespace integral

// The rule on precomputed points (integral::triangleGaussPoints of a, b, c; the same value as
// wIntegralTriangleGauss7 on them, to round-off), nW as there; the kernels of lib/kernels
// (Wendland C2: 6 coefficients, one piece; cubic spline 4, two; quintic spline 6, three) on
// all lanes at once, others lane by lane.
SPH_HOST_DEVICE inline Real wIntegralTriangleGauss7Points(const IntegralKernel<3>& K, int nW, const Vec3& x,
                                                         const integral::TriangleGaussPoints& g, Real area) {
    using namespace integral;
    if (nW <= 6 && K.nPieces == 1) return wIntegralGauss7PointsN<6, 1>(K, x, g, area);
    if (nW <= 4 && K.nPieces == 2) return wIntegralGauss7PointsN<4, 2>(K, x, g, area);
    if (nW <= 6 && K.nPieces == 3) return wIntegralGauss7PointsN<6, 3>(K, x, g, area);
    return wIntegralGauss7PointsScalar<kMaxCoef>(K, x, g, area);
}

// The 7-point rule for int_s W dS over the triangle a, b, c of area `area`, seen from x;
// nW = integral::polynomialCount(K.w, K.nPieces) (4: cubic spline, 6: Wendland C2 and the
// quintic spline).
SPH_HOST_DEVICE inline Real wIntegralTriangleGauss7(const IntegralKernel<3>& K, int nW, const Vec3& x, const Vec3& a,
                                                   const Vec3& b, const Vec3& c, Real area) {
    if (nW <= 4) return integral::wIntegralTriangleGauss7N<4>(K, x, a, b, c, area);
    if (nW <= 6) return integral::wIntegralTriangleGauss7N<6>(K, x, a, b, c, area);
    return integral::wIntegralTriangleGauss7N<integral::kMaxCoef>(K, x, a, b, c, area);
}

} // namespace sph
