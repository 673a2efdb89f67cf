#pragma once
// Monaghan (1992) artificial viscosity: for approaching pairs (v_ij . x_ij < 0)
//   Pi_ij = -alpha cbar_ij mu_ij / rhobar_ij,  mu_ij = h v_ij . x_ij / (r^2 + eta^2),
//   dv_i/dt += -m_j Pi_ij grad_i W_ij.

#include "physics/PairContext.h"

namespace sph {

struct ArtificialViscosity {
    Real alpha, h;

    template <int D>
    SPH_HOST_DEVICE void addAcceleration(const PairContext<D>& c, Vec<D>& acc) const {
        if (c.vDotX >= 0) return;
        const Real mu = h * c.vDotX * c.invR2Eta2;
        const Real cbar = Real(0.5) * (c.ci + c.cj);
        const Real rhobar = Real(0.5) * (c.rhoi + c.rhoj);
        const Real pi = -alpha * cbar * mu / rhobar;
        acc -= (c.mj * pi * c.F) * c.xij;
    }
};

} // namespace sph
