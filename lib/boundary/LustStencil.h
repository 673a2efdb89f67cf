#pragma once
// The local uniform stencil of LUST (Fourtakas, Vacondio & Rogers; the seed talk, part 2): the
// lattice offsets o of spacing dp around the centre of a fluid particle's stencil, covering the
// kernel support wherever x_i lies within half a lattice cell of the centre (radius
// support + dp sqrt(D)/2). The pair loop keeps those with 0 < |x_i - x_k| < support that lie in
// the solid (boundary/LustFictitious.h).
//
// The centre is the case-lattice point nearest to x_i, not x_i itself
// (docs/boundary-conditions.md, "Stencil anchoring"): a stencil that moves rigidly with x_i
// exerts a force that does not depend on the particle's distance to the wall, and the still
// tank went unstable at its corners within 0.25 s that way (measured). Anchored to the lattice,
// a fictitious particle enters and leaves the stencil at the edge of the support, where W and
// grad W vanish, so the sum is continuous in x_i; for a particle on a lattice point (a fluid
// at rest as sphPreProcess builds it) the two stencils are the same.

#include "core/Config.h"
#include "core/Vec.h"

#include <cmath>
#include <vector>

namespace sph {

template <int D>
struct LustStencil {
    std::vector<Vec<D>> offset;   // o_q = x_k - centre, lexicographic (last axis slowest)
    Real volume = 0;              // dp^D: m_k = rho_k dp^D
    Real dp = 0;
    Real radius = 0;              // largest |o_q| considered
};

// Offsets of the lattice dp Z^D with |o| < radius, the centre excluded only when radius is
// at most the support (an anchored stencil includes it: x_i is not at the centre in general).
template <int D>
LustStencil<D> makeLustStencil(Real dp, Real radius, bool withCentre) {
    LustStencil<D> s;
    s.dp = dp;
    s.radius = radius;
    s.volume = std::pow(dp, D);
    const int m = int(std::ceil(radius / dp));
    const Real radius2 = radius * radius;
    int idx[D];
    for (int k = 0; k < D; ++k) idx[k] = -m;
    for (;;) {
        Vec<D> o;
        for (int k = 0; k < D; ++k) o[k] = idx[k] * dp;
        const Real r2 = norm2(o);
        if ((withCentre || r2 > Real(1e-12) * dp * dp) && r2 < radius2) s.offset.push_back(o);
        int k = 0;
        while (k < D && ++idx[k] > m) idx[k++] = -m;
        if (k == D) break;
    }
    return s;
}

} // namespace sph
