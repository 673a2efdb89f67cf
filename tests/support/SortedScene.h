#pragma once
// A particle set in the cell order of a grid, with the Tait pressure and sound speed of each
// particle: what a force model's evaluate() expects (the solver sorts by cell before every
// evaluation). Shared by the one-evaluation tests of the wall modes (tests/boundary,
// tests/physics).

#include "core/ParticleSet.h"
#include "neighbours/CellGrid.h"

#include <cstdint>
#include <vector>

namespace sph::testing {

// P reordered by grid.sort (grid must be set up); asFluid: every particle typed fluid.
template <int D>
ParticleSet<D> sortedByCell(CellGrid<D>& grid, const ParticleSet<D>& P, bool asFluid = false) {
    std::vector<std::uint32_t> perm;
    grid.sort(P.x, perm);
    ParticleSet<D> Q;
    for (auto k : perm)
        Q.push_back(P.x[k], P.v[k], P.rho[k], P.mass[k], P.h[k], asFluid ? ParticleType::fluid : ParticleType(P.type[k]),
                    P.id[k]);
    return Q;
}

// p and c of each particle of Q from the equation of state eos (pressure(rho), soundSpeed(rho)).
template <int D, class Eos>
void pressureAndSoundSpeed(const ParticleSet<D>& Q, const Eos& eos, std::vector<Real>& p, std::vector<Real>& c) {
    p.resize(Q.size());
    c.resize(Q.size());
    for (std::size_t i = 0; i < Q.size(); ++i) {
        p[i] = eos.pressure(Q.rho[i]);
        c[i] = eos.soundSpeed(Q.rho[i]);
    }
}

} // namespace sph::testing
