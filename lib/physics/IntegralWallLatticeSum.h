#pragma once
// The wall lattice's kernel-gradient sum of eqs. I-9w and I-10w for the uniform INTEGRAL loop
// (physics/ForceEvaluationIntegral.h, IntegralWallLatticePressure; docs/formulation.md):
//   G^w_i = sum over the wall particles j within the support of V_j grad_i W_ij
//         = sum_j V_j F(r_ij) x_ij,
// and, for the guard (physics/IntegralPressureForm.h), the wall particles' coverage
//   psi_i = sum over the same j of V_j W_ij.
// Read from the per-cell wall lists of the boundary pass (IntegralInput::wallStart, wallX,
// wallVolume; boundary/IntegralBoundary.cpp), over the stencil rows of x_i's cell as
// CellGrid::forEachNeighbourRange visits them (the same rows, in the same order): the same wall
// particles j in the same order as a scan of every particle of those cells that skips the fluid,
// and so the same sum bit for bit (IntegralWallLists.SumMatchesTheScanOfTheCells), while only
// the wall particles are read, from packed copies of x_j and V_j. The scan of every particle
// cost 6-8 % of a 2-D dam break step (docs/performance.md, "Eighth session").

#include "core/Config.h"
#include "core/Vec.h"
#include "neighbours/CellGrid.h"

#include <cmath>
#include <cstdint>

namespace sph {

// Inlined into the loop's finish step (not inlined, g++ called it once per near-wall particle:
// 8 % more of this gather's profile samples).
template <int D, class Kernel>
[[gnu::always_inline]] inline Vec<D> wallLatticeSum(const CellGrid<D>& grid, const std::uint32_t* wallStart,
                                                    const Vec<D>* wallX, const Real* wallVolume, const Kernel& kernel,
                                                    Real support2, const Vec<D>& xi, Real& coverage) {
    const int kc = grid.cellsPerRadius();
    const int* nAxis = grid.cellsPerAxis();
    int lo[D], hi[D];
    for (int a = 0; a < D; ++a) {
        const int c = grid.coord(xi, a);
        lo[a] = c - kc > 0 ? c - kc : 0;
        hi[a] = c + kc < nAxis[a] ? c + kc : nAxis[a] - 1;
    }
    // gw is a local of this function's own loops (a lambda taking it by reference kept it in
    // memory when the function was not inlined: a store and reload per term). The test
    // r2 < support2 stays a branch: a branch-free form (every candidate's F, times 0 or 1) cost
    // more (1.28x this loop's profile samples on damBreak2D to 1 s): about half the candidates
    // lie beyond the support, and their F is more work than the mispredictions.
    Vec<D> gw = Vec<D>::zero();
    Real psi = 0;
    const std::int64_t nx = nAxis[0];
    const int z0 = D == 3 ? lo[D - 1] : 0, z1 = D == 3 ? hi[D - 1] : 0;
    for (int z = z0; z <= z1; ++z)
        for (int y = lo[1]; y <= hi[1]; ++y) {
            const std::int64_t r = D == 3 ? (std::int64_t(z) * nAxis[1] + y) * nx : std::int64_t(y) * nx;
            const std::uint32_t qe = wallStart[r + hi[0] + 1];
            for (std::uint32_t q = wallStart[r + lo[0]]; q < qe; ++q) {
                const Vec<D> xij = xi - wallX[q];
                const Real r2 = norm2(xij);
                if (r2 < support2) {
                    const Real rr = std::sqrt(r2);
                    gw += (wallVolume[q] * kernel.F(rr)) * xij;
                    psi += wallVolume[q] * kernel.W(rr);
                }
            }
        }
    coverage = psi;
    return gw;
}

} // namespace sph
