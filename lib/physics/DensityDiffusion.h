#pragma once
// delta-SPH density diffusion terms added to the continuity equation of fluid particle i
// for fluid neighbours j (Molteni & Colagrossi 2009; Fourtakas et al. 2019):
//   drho_i/dt += 2 delta h c0 sum_j psi_ij (x_ji . grad_i W_ij) / (r^2 + eta^2) m_j / rho_j,
// with x_ji . grad_i W_ij = -F r^2. Each term is a policy type so a case that turns it off
// compiles it out of the pair loop.

#include "physics/PairContext.h"

namespace sph {

struct NoDensityDiffusion {
    template <int D>
    SPH_HOST_DEVICE Real rate(const PairContext<D>&, const Vec<D>&) const { return 0; }
};

// psi_ij = rho_j - rho_i.
struct DensityDiffusionMolteni {
    Real twoDeltaHC0;   // 2 delta h c0

    template <int D>
    SPH_HOST_DEVICE Real rate(const PairContext<D>& c, const Vec<D>&) const {
        return twoDeltaHC0 * (c.rhoj - c.rhoi) * (-c.F * c.r2) * c.invR2Eta2 * c.mj / c.rhoj;
    }
};

// psi_ij = (rho_j - rho_i) - rho^H_ji: only the dynamic part of the density difference
// diffuses, so a still column keeps its hydrostatic density. The hydrostatic difference is
// rho^H_ji = rho0 [(1 + (rho0 g . x_ji) / B)^(1/gamma) - 1]; with eps = rho0 g . x_ji / B of
// order 1e-3 over a kernel support, its second-order Taylor series eps/gamma
// + (1/gamma)(1/gamma - 1) eps^2 / 2 is exact to 1e-9 rho0 and avoids a pow() per pair.
struct DensityDiffusionFourtakas {
    Real twoDeltaHC0;
    Real rho0;
    Real rho0OverB;     // rho0 / B
    Real invGamma;

    template <int D>
    SPH_HOST_DEVICE Real rate(const PairContext<D>& c, const Vec<D>& gravity) const {
        // x_ji = -x_ij: hydrostatic pressure rises along gravity.
        const Real eps = -rho0OverB * dot(gravity, c.xij);
        const Real rhoH = rho0 * eps * invGamma * (1 + Real(0.5) * (invGamma - 1) * eps);
        return twoDeltaHC0 * ((c.rhoj - c.rhoi) - rhoH) * (-c.F * c.r2) * c.invR2Eta2 * c.mj / c.rhoj;
    }
};

} // namespace sph
