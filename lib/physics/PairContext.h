#pragma once
// What one fluid particle i knows about one neighbour j inside the kernel support; the small
// policy types of physics/ (viscosity, density diffusion) read only this.

#include "core/Config.h"
#include "core/Vec.h"

namespace sph {

template <int D>
struct PairContext {
    Vec<D> xij;        // x_i - x_j
    Vec<D> vij;        // v_i - v_j
    Real r2;           // |x_ij|^2
    Real invR2Eta2;    // 1 / (r^2 + eta^2)
    Real F;            // grad_i W_ij = F x_ij (F < 0 inside the support)
    Real vDotX;        // v_ij . x_ij
    Real rhoi, rhoj, ci, cj, mj;
};

} // namespace sph
