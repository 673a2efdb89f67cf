#pragma once
// Laminar viscosity (Lo & Shao 2002; Morris et al. 1997):
//   dv_i/dt += sum_j m_j 4 nu (x_ij . grad_i W_ij) / ((rho_i + rho_j)(r^2 + eta^2)) v_ij,
// with x_ij . grad_i W_ij = F r^2.

#include "physics/PairContext.h"

namespace sph {

struct LaminarViscosity {
    Real nu;

    template <int D>
    SPH_HOST_DEVICE void addAcceleration(const PairContext<D>& c, Vec<D>& acc) const {
        const Real s = c.mj * 4 * nu * c.F * c.r2 * c.invR2Eta2 / (c.rhoi + c.rhoj);
        acc += s * c.vij;
    }
};

} // namespace sph
