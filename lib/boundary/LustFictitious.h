#pragma once
// LUST's contribution to the momentum and continuity equations of one fluid particle i
// (the seed talk, part 2; Fourtakas, Vacondio & Rogers):
//   dv_i/dt   += - sum_k m_k ((p_i + p_k)/(rho_i rho_k) + Pi_ik) grad_i W_ik
//   drho_i/dt +=   sum_k m_k (v_i - v_k) . grad_i W_ik
// over the stencil points k (boundary/LustStencil.h) inside the support that lie in the solid,
// phi(x_k) < 0 (boundary/WallDistanceField.h); the ones on the fluid side are discarded.
// Each kept k has
//   p_k   = max(p_i + rho_i g . (x_k - x_i), 0) the hydrostatic continuation of p_i, written
//           with the gravity vector g (so it holds on side and sloping walls too); the talk
//           corrects the density instead, rho_k = rho_i + rho0 [(rho0 g_z x_ik . n / B + 1)^(1/7)
//           - 1], which overshoots at depth (lustPressure below); never below 0, as DBC wall
//           particles (a wall above the free surface pulls no fluid to it);
//   rho_k = the Tait density of p_k             (series about rho_i, lustDensity)
//   m_k   = rho_k dp^D
//   v_k   = -(d_k / d_i) v_i                    Takeda et al. (1994) anti-symmetric mirror
// for a fixed wall (u_v = 0), with d_i = phi(x_i) the fluid particle's distance to the wall and
// d_k = -phi(x_k) the fictitious particle's depth in the solid: the velocity is extrapolated
// linearly through zero at the wall, the talk's u_k = (u_i - u_v)(x_vk . n)/(x_iv . n) - u_v with
// x_vk = x_k - x_v. A particle that has come closer to the wall than dMin (dp/4), or crossed it,
// uses d_i = dMin: the ratio stays bounded (at most support/dMin, about 10 for h/dp = 1.3).
// The pair terms are the fluid-fluid ones (pressure, the case's viscosity policy); density
// diffusion is not applied to fictitious pairs: rho_k - rho_i is the hydrostatic difference,
// which the Fourtakas term does not diffuse anyway, and a Molteni term would only pull i
// towards a value derived from i itself.

#include "boundary/LustKeptStencil.h"
#include "boundary/WallModes.h"
#include "physics/PairContext.h"
#include "physics/TaitEquationOfState.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace sph {

inline constexpr int kLustBatch = 64;

// The centre of i's stencil: the case-lattice point nearest to x_i.
// m: its lattice coordinates, integer-valued (the key of the table of solid stencil points,
// boundary/LustKeptStencil.h, which computes the centre of a node the same way).
template <int D>
SPH_HOST_DEVICE inline Vec<D> lustCentre(const LustInput<D>& L, const Vec<D>& xi, Real* m) {
    Vec<D> c;
    for (int k = 0; k < D; ++k) {
        m[k] = std::nearbyint((xi[k] - L.anchor[k]) / L.dp);
        c[k] = L.anchor[k] + L.dp * m[k];
    }
    return c;
}
template <int D>
SPH_HOST_DEVICE inline Vec<D> lustCentre(const LustInput<D>& L, const Vec<D>& xi) {
    Real m[D];
    return lustCentre(L, xi, m);
}

// p_k, the hydrostatic continuation of i's pressure to the fictitious point:
//   p_k = max(p_i + rho_i g . (x_k - x_i), 0),   x_ik = x_i - x_k
// (dp/dz = -rho g, with i's own density). Not the talk's density form
// rho_k = rho_i + rho0 [(1 + rho0 g . (x_k - x_i)/B)^(1/gamma) - 1]: that adds the density step
// of the hydrostatic column at rho = rho0, but at depth dp/drho = c^2 is larger by
// (rho/rho0)^(gamma - 1) (1.058 at 1.5 m with c0 = 38 m/s), so its fictitious pressures grew
// 5.8 % too fast with depth below the floor and pushed the bottom row up by 2.8 % of g
// (docs/boundary-conditions.md, "The fictitious pressure", measured). Never below 0, as
// before (a point of a side wall above the free surface pulls no fluid to it).
template <int D>
SPH_HOST_DEVICE inline Real lustPressure(const LustInput<D>& L, Real rhoi, Real pi, const Vec<D>& xik) {
    const Real pk = pi - rhoi * dot(L.gravity, xik);
    return pk > 0 ? pk : Real(0);
}

// rho_k on the Tait curve for p_k: rho_k = rho_i (1 + u)^(1/gamma), u = (p_k - p_i)/(p_i + B),
// by its third-order series (|u| < 1e-2 over a support: exact to 0.03 u^4 rho_i, below 1e-9
// rho_i; no pow() per fictitious particle); rho0 where p_k is held at 0.
template <int D>
SPH_HOST_DEVICE inline Real lustDensity(const LustInput<D>& L, Real rhoi, Real pi, Real pk) {
    if (pk <= 0) return L.rho0;
    const Real u = (pk - pi) / (pi + L.B);
    const Real g = L.invGamma;
    return rhoi * (1 + u * g * (1 + Real(0.5) * (g - 1) * u * (1 + (g - 2) * u / 3)));
}

// One kept fictitious particle k of i (x_ik = x_i - x_k, phi_k = phi(x_k) < 0): the pair terms
// of the header comment.
template <int D, class Kernel, class Viscosity>
SPH_HOST_DEVICE inline void addLustPair(const LustInput<D>& L, const Kernel& kernel, const Viscosity& visc,
                                        const TaitEquationOfState& eos, Real eta2, Real h, const Vec<D>& xik,
                                        Real phiK, Real invDi, const Vec<D>& vi, Real rhoi, Real pi, Real ci,
                                        Vec<D>& a, Real& drho, Real& muI) {
    const Real pk = lustPressure(L, rhoi, pi, xik);
    const Real rhok = lustDensity(L, rhoi, pi, pk);
    const Real ck = eos.soundSpeed(rhok);
    const Real mk = rhok * L.volume;
    const Vec<D> vk = (phiK * invDi) * vi;   // phi_k < 0: -(d_k/d_i) v_i
    const Real r2 = norm2(xik);
    const Real F = kernel.F(std::sqrt(r2));
    const Vec<D> vik = vi - vk;
    const Real vDotX = dot(vik, xik);
    drho += mk * vDotX * F;
    PairContext<D> c{xik, vik, r2, 1 / (r2 + eta2), F, vDotX, rhoi, rhok, ci, ck, mk};
    a -= (mk * (pi + pk) / (rhoi * rhok) * F) * xik;
    visc.addAcceleration(c, a);
    muI = std::max(muI, std::fabs(h * vDotX * c.invR2Eta2));
}

// The stencil points are visited in stencil order either way, so the sums are the same to the
// bit with and without the table: from the table (L.kept, boundary/LustKeptStencil.h), the
// offsets of i's node that lie in the solid, of which those inside the support are kept and
// their phi interpolated; for a node the table does not list (or no table), every stencil point
// is tested against the support and those inside it are interpolated in the distance grid.
template <int D, class Kernel, class Viscosity>
SPH_HOST_DEVICE inline void addLustFictitious(const LustInput<D>& L, std::size_t i, const Kernel& kernel,
                                              const Viscosity& visc, const TaitEquationOfState& eos, Real eta2,
                                              Real h, const Vec<D>& xi, const Vec<D>& vi, Real rhoi, Real pi, Real ci,
                                              Vec<D>& acc, Real& drho, Real& muI) {
    Vec<D> a = Vec<D>::zero();
    const Real di = L.field->value(xi);
    if (di < L.nearWall) {
        const Real invDi = 1 / std::max(di, L.dMin);
        Real m[D];
        const Vec<D> centre = lustCentre(L, xi, m);
        const typename LustKeptStencil<D>::Span s = L.kept ? L.kept->find(m) : typename LustKeptStencil<D>::Span{};
        int kept[kLustBatch];
        if (s.mask) {
            for (int w = 0; w < s.words; ++w) {
                // the solid offsets of this word of the mask (ascending q) inside the support
                int ns = 0;
                for (std::uint64_t bits = s.mask[w]; bits != 0; bits &= bits - 1) {
                    const int q = 64 * w + std::countr_zero(bits);
                    const Real r2 = norm2(xi - (centre + L.offset[q]));
                    kept[ns] = q;
                    ns += (r2 < L.support2) & (r2 > L.selfR2);
                }
                for (int u = 0; u < ns; ++u) {
                    const int q = kept[u];
                    const Real phi = L.field->value(centre + L.offset[q]);
                    addLustPair(L, kernel, visc, eos, eta2, h, xi - (centre + L.offset[q]), phi, invDi, vi, rhoi, pi,
                                ci, a, drho, muI);
                }
            }
        } else {
            Real phiK[kLustBatch];
            for (int q0 = 0; q0 < L.count; q0 += kLustBatch) {
                const int q1 = std::min(L.count, q0 + kLustBatch);
                // branch-free compaction, twice: the stencil points inside the support (a distance
                // test, about half of the table in 3-D), then those of them in the solid (one
                // interpolation each)
                int ns = 0;
                for (int q = q0; q < q1; ++q) {
                    const Real r2 = norm2(xi - (centre + L.offset[q]));
                    kept[ns] = q;
                    ns += (r2 < L.support2) & (r2 > L.selfR2);
                }
                int nk = 0;
                for (int t = 0; t < ns; ++t) {
                    const int q = kept[t];
                    const Real phi = L.field->value(centre + L.offset[q]);
                    kept[nk] = q;
                    phiK[nk] = phi;
                    nk += phi < 0;
                }
                for (int t = 0; t < nk; ++t)
                    addLustPair(L, kernel, visc, eos, eta2, h, xi - (centre + L.offset[kept[t]]), phiK[t], invDi, vi,
                                rhoi, pi, ci, a, drho, muI);
            }
        }
    }
    acc += a;
    L.wallAcc[i] = a;
}

} // namespace sph
