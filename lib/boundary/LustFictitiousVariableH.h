#pragma once
// LUST's fictitious particles of one fluid particle i of a variable-resolution case (the
// variable-h pair loop, physics/ForceEvaluationVariableH.h, with LustWalls). The physics is the
// uniform one (boundary/LustFictitious.h: a regular stencil of fictitious particles of the
// particle's own spacing, kept where the wall's signed distance is negative, with the
// hydrostatic pressure, its Tait density and Takeda's mirrored velocity), at i's own
// resolution:
//   spacing   dp_i = dp / n_i,  n_i = max(1, nearest integer to (m0 / m_i)^(1/D)),
//             m0 = rho0 dp^D the base mass: the particle's spacing from its mass (the square
//             2-D stencil's daughters, lambda = 1/4: n = 2; the 3-D cube's, 1/8: n = 2),
//             rounded to a whole fraction of dp (the initial masses are rho(z) dp^D, so the
//             ratio is 1 only to the hydrostatic density ratio, 1e-3);
//   lattice   the points a + (dp_i - dp)/2 (1, .., 1) + dp_i Z^D, a a point of the case lattice
//             (LustInput::anchor): the lattice of the centres of the case cells divided n_i
//             times along each axis, so a wall face, a face of the case cells (half a lattice
//             step from the first wall and fluid rows), is a face of the refined cells too,
//             and the kept points tile the solid as a uniform case at spacing dp_i would
//             (a fixed lattice, as the uniform stencil anchored to the case lattice, not a
//             stencil centred on x_i: one moving rigidly with x_i made the still tank
//             unstable at its corners, boundary/LustStencil.h);
//   kept      the lattice points k with 0 < |x_i - x_k| < support(h_i) and phi(x_k) < 0, chosen
//             directly with the signed-distance field (no table: LustKeptStencil lists the
//             case lattice only), in lexicographic order (last axis slowest);
//   kernel    at h_i: F(r, h_i) = (h0/h_i)^(D+2) F(r h0/h_i, h0), the variable-h loop's s, sF;
//   mass      m_k = rho_k dp_i^D;  Takeda's lower bound dMin = dp_i / 4.
// A particle with h_i = h0 and n_i = 1 (every unrefined particle) takes addLustFictitious
// itself, the uniform LUST with its table: the same fictitious particles, the same sums to the
// bit as the uniform loop. (n_i = 1 and h_i != h0, a merged particle: the case lattice, the
// kernel at h_i.) docs/boundary-conditions.md, "Variable resolution with LUST walls".
// The distance grid reaches 2 support(h0) + dp beyond the walls (LustBoundary.cpp): enough for
// every particle with support(h_i) <= support(h0) + dp/2 (daughters keep alpha h = 0.9 h).

#include "boundary/LustFictitious.h"

#include <cmath>

namespace sph {

// The kernel of reference h0 evaluated at h_i: W(r, h) = h^-D f(r/h), so
// F(r, h_i) = sF F(r s, h0) with s = h0/h_i and sF = s^(D+2).
template <class Kernel>
struct LustKernelAtH {
    const Kernel& kernel;
    Real s, sF;
    SPH_HOST_DEVICE Real F(Real r) const { return sF * kernel.F(r * s); }
};

// n_i of the header: the refinement of i's fictitious lattice, from m0/m_i (baseMass m0).
template <int D>
SPH_HOST_DEVICE inline int lustRefinement(Real mi, Real baseMass) {
    const Real n = std::nearbyint(std::pow(baseMass / mi, Real(1) / D));
    return n < 1 ? 1 : static_cast<int>(n);
}

// i's fictitious sums at its own resolution (header). kernel0: the kernel at h0 (support
// support0); si = h0/h_i, sFi = si^(D+2); visc: the case's viscosity policy at h_i; eta2i =
// 0.01 h_i^2 (prm.eta2 when h_i = h0); muI as the uniform loop's, at h_i. Writes L.wallAcc[i].
template <int D, class Kernel, class Viscosity>
SPH_HOST_DEVICE inline void addLustFictitiousVariableH(const LustInput<D>& L, std::size_t i, const Kernel& kernel0,
                                                       Real support0, Real si, Real sFi, Real mi,
                                                       const Viscosity& visc, const TaitEquationOfState& eos,
                                                       Real eta2i, Real hi, const Vec<D>& xi, const Vec<D>& vi,
                                                       Real rhoi, Real pi, Real ci, Vec<D>& acc, Real& drho,
                                                       Real& muI) {
    const Real baseMass = L.rho0 * L.volume;
    // n_i = 1 exactly when m0/m_i < 1.5^D (no pow() for the particles far from a wall)
    constexpr Real kRoundUp = D == 2 ? Real(2.25) : Real(3.375);
    if (si == 1 && mi * kRoundUp > baseMass) {   // unrefined: the uniform LUST, its table and its order
        addLustFictitious<D>(L, i, kernel0, visc, eos, eta2i, hi, xi, vi, rhoi, pi, ci, acc, drho, muI);
        return;
    }
    Vec<D> a = Vec<D>::zero();
    const Real supportI = support0 / si;
    const Real di = L.field->value(xi);
    if (di < supportI) {
        const Real dpI = L.dp / Real(lustRefinement<D>(mi, baseMass));
        LustInput<D> Li = L;   // the fictitious state's constants; the volume at i's spacing
        Li.volume = std::pow(dpI, Real(D));
        const Real support2 = supportI * supportI, selfR2 = Real(1e-18) * support2;
        const Real invDi = 1 / std::max(di, Real(0.25) * dpI);
        const LustKernelAtH<Kernel> kernel{kernel0, si, sFi};
        // the lattice points in the box |x - x_i|_inf < support_i, last axis slowest
        Vec<D> base;
        long mLo[D], mHi[D], m[D];
        for (int k = 0; k < D; ++k) {
            base[k] = L.anchor[k] + Real(0.5) * (dpI - L.dp);
            mLo[k] = long(std::ceil((xi[k] - supportI - base[k]) / dpI));
            mHi[k] = long(std::floor((xi[k] + supportI - base[k]) / dpI));
            m[k] = mLo[k];
        }
        bool any = true;
        for (int k = 0; k < D; ++k) any = any && mLo[k] <= mHi[k];
        while (any) {
            Vec<D> xk;
            for (int k = 0; k < D; ++k) xk[k] = base[k] + dpI * Real(m[k]);
            const Vec<D> xik = xi - xk;
            const Real r2 = norm2(xik);
            if (r2 < support2 && r2 > selfR2) {
                const Real phi = L.field->value(xk);
                if (phi < 0)
                    addLustPair(Li, kernel, visc, eos, eta2i, hi, xik, phi, invDi, vi, rhoi, pi, ci, a, drho, muI);
            }
            int k = 0;
            while (k < D && ++m[k] > mHi[k]) m[k] = mLo[k], ++k;
            if (k == D) break;
        }
    }
    acc += a;
    L.wallAcc[i] = a;
}

} // namespace sph
