#pragma once
// The wall lattice's kernel-gradient sum of eqs. I-9w and I-10w at a particle's own smoothing
// length (variable resolution; docs/formulation.md "I-9w and I-10w at h_i"), for the variable-h INTEGRAL
// loop (physics/ForceEvaluationVariableH.h with IntegralWalls):
//   G^w_i(h_i) = sum over the wall particles j within support(h_i) of V_j grad_i W(x_ij, h_i),
// with one kernel object at h0 scaled as the loop does it, F(r, h_i) = s_i^(D+2) F(r s_i, h0),
// s_i = h0/h_i. Why h_i and not the pair's h_j of the variable-h momentum equation: in a region of
// uniform h_i (the partners of a particle next to a wall have its h, the fluid lattice continued
// into the wall would have it too) the own-pressure term p_i/rho_i^2 F(r, h_i) and the partners'
// p_j/rho_j^2 F(r, h_j) are both at h_i, and so is the continuity term's rho_i V_j v_ij . grad W(h_i):
// the fluid's sum is -G^w_i(h_i) there, and G^w_i(h_i) + grad gamma_i(h_i) is the lattice's defect
// that the uniform loop's correction removes (at h_i = h0 it is that loop's sum, to the bit).
//
// The wall particles are the COARSE lattice continued (sphPreProcess fills the walls at the case's
// dp), while a refined particle's own lattice is finer. `sub` > 1 sums each wall particle as the
// sub^D points of the sub-lattice of spacing dp_j / sub that splits it (dp_j = V_j^(1/D), the points
// at the centres of the sub-cells, each V_j / sub^D): for a particle refined by the square
// splitting stencil (daughters dp/4 off the mother along each axis) with sub = 2 that is its own
// lattice continued into the wall, the lattice whose full sum vanishes. Measured on a refined
// 2-D tank at rest (h0/dp 1.3, h_i = 0.9 h0; VariableHIntegral.WallLatticeFormOnARefinedLatticeAtAWall):
// the first row's |G^w_i + grad gamma_i| is 0.077 |grad gamma_i| on the coarse wall lattice as it
// is, 0.021 on the sub-lattice, and the worst row's imbalance 0.80 g and 0.017 g (symmetric form,
// no correction: 0.33 g). For stencils whose daughters are on no cubic lattice (hexagonal,
// icosahedron) the sub-lattice is a finer quadrature of the wall's kernel integral, so d_i and the
// correction shrink towards the symmetric form's instead of adding the coarse lattice's error.
// The sub-points lie dp_j/4 (sub = 2, per axis) from their wall particle, and only wall particles
// in the grid's stencil around x_i (at least the largest support S per axis) are visited: every
// sub-point within support_i is found when support_i + dp_j/4 <= S, true for a refined particle
// (h_i <= 0.9 h0: 0.1 S = 0.2 h0 >= dp/4 for h0/dp >= 1.25; the cells also carry a skin).
//
// The guard (IntegralWallLatticePressure::weight) and the terms themselves are applied by the loop;
// `coverage`, when given, receives the guard's psi_i = sum over the wall particles of V_j W(x_ij, h_i)
// (the wall particles as they are, not the sub-lattice: it asks only whether they fill the wall).

#include "core/Config.h"
#include "core/ParticleSet.h"
#include "core/Vec.h"
#include "neighbours/CellGrid.h"

#include <cmath>
#include <cstdint>

namespace sph {

// volI: the particle's volume m_i/rho_i; maxSub: the largest sub used (1: the wall lattice as
// it is). A wall particle j is summed as the sub^D points of its sub-lattice, sub =
// round((V_j/V_i)^(1/D)) clamped to [1, maxSub]; sub = 1 (a particle of the walls' resolution)
// is the plain sum, term for term the uniform loop's (physics/ForceEvaluationIntegral.h).
//
// Which lattice continues a refined particle's into the wall depends on what lies between: its
// own (refined particles down to the wall: the sub-lattice) or the coarse one (sphFoam's wall
// clearance at splitting holds the first row coarse, docs/variable-resolution.md: the coarse
// row and the coarse wall particles are one lattice). With wallSide (a unit vector from the
// particle towards the wall, -grad gamma_i/|grad gamma_i|) and volW (the wall particles' volume)
// the sum is the blend G^w = (1 - f) G^w(sub 1) + f G^w(sub), f the share of the fluid between
// the particle and the wall that is refined, weighted by each fluid neighbour's part in the
// kernel-gradient sum towards the wall, omega_j = V_j max(0, grad_i W(x_ij, h_i) . wallSide)
// (a neighbour beside or above the particle weighs nothing, one at the support's edge little:
// f moves smoothly as particles move); a particle with no fluid towards the wall (the first row)
// takes f = 1. Refined: V_j < volW / 1.5^D (sub_j = round((volW/V_j)^(1/D)) >= 2).
template <int D, class Kernel>
inline Vec<D> wallLatticeGradientAtH(const CellGrid<D>& grid, const Vec<D>* x, const Real* m, const Real* rho,
                                     const std::uint8_t* type, const Kernel& kernel, const Vec<D>& xi, Real si,
                                     Real sFi, Real sup2i, Real volI, int maxSub, const Vec<D>& wallSide = Vec<D>::zero(),
                                     Real volW = 0, Real* coverage = nullptr) {
    constexpr std::uint8_t fluid = static_cast<std::uint8_t>(ParticleType::fluid);
    Vec<D> gw = Vec<D>::zero(), gwSub = Vec<D>::zero();
    // sub, the sub-lattice's step and the reach of a wall particle's sub-points, computed again
    // only when V_j changes (the walls' particles share one volume: one root per particle i, not
    // one per wall particle); a wall particle farther than support_i + its sub-points' largest
    // offset (half the diagonal of dp_j (1 - 1/sub)) has none within the support and is skipped
    // whole (the same sum: those points would add nothing).
    Real lastV = -1, dpj = 0, step = 0, vk = 0, reach2 = 0;
    int sub = 1, nSub = 1;
    bool anySub = false;
    const Real sqrtD = D == 2 ? Real(1.4142135623730951) : Real(1.7320508075688772);
    const Real fineFactor = D == 2 ? Real(2.25) : Real(3.375);   // 1.5^D
    // the blend needs the fluid neighbours only for a particle finer than the walls
    const bool blend = maxSub > 1 && volW > 0 && volI * fineFactor < volW;
    Real wAll = 0, wFine = 0, psi = 0;
    grid.forEachNeighbourRange(xi, [&](std::uint32_t jb, std::uint32_t je) {
        for (std::uint32_t j = jb; j < je; ++j) {
            if (type[j] == fluid) {
                if (blend) {
                    const Vec<D> xij = xi - x[j];
                    const Real r2 = norm2(xij);
                    if (r2 < sup2i && r2 > 0) {
                        const Real vj = m[j] / rho[j];
                        // grad_i W(x_ij, h_i) . wallSide = F x_ij . wallSide (F <= 0: > 0 for x_j towards the wall)
                        const Real om = vj * (sFi * kernel.F(std::sqrt(r2) * si)) * dot(xij, wallSide);
                        if (om > 0) {
                            wAll += om;
                            if (vj * fineFactor < volW) wFine += om;
                        }
                    }
                }
                continue;
            }
            const Real vj = m[j] / rho[j];
            if (maxSub > 1 && vj != lastV) {
                lastV = vj;
                const Real ratio = D == 2 ? std::sqrt(vj / volI) : std::cbrt(vj / volI);
                sub = static_cast<int>(std::lround(ratio));
                sub = sub < 1 ? 1 : (sub > maxSub ? maxSub : sub);
                nSub = sub;
                for (int a = 1; a < D; ++a) nSub *= sub;
                dpj = D == 2 ? std::sqrt(vj) : std::cbrt(vj);
                step = dpj / sub;
                vk = vj / nSub;
                const Real reach = std::sqrt(sup2i) + Real(0.5) * (dpj - step) * sqrtD;
                reach2 = reach * reach;
            }
            const Vec<D> xij = xi - x[j];
            const Real r2 = norm2(xij);
            if (coverage && r2 < sup2i) psi += vj * kernel.W(std::sqrt(r2) * si);   // W(r, h_i) = s_i^D W(r s_i, h0)
            if (sub == 1) {
                if (r2 < sup2i) {
                    const Vec<D> t = (vj * (sFi * kernel.F(std::sqrt(r2) * si))) * xij;
                    gw += t;
                    gwSub += t;
                }
                continue;
            }
            if (r2 >= reach2) continue;
            anySub = true;
            if (blend && r2 < sup2i) gw += (vj * (sFi * kernel.F(std::sqrt(r2) * si))) * xij;
            for (int k = 0; k < nSub; ++k) {
                Vec<D> xk = x[j];
                int rest = k;
                for (int a = 0; a < D; ++a) {
                    xk[a] += (rest % sub + Real(0.5)) * step - Real(0.5) * dpj;
                    rest /= sub;
                }
                const Vec<D> xik = xi - xk;
                const Real rk2 = norm2(xik);
                if (rk2 < sup2i) gwSub += (vk * (sFi * kernel.F(std::sqrt(rk2) * si))) * xik;
            }
        }
    });
    if (coverage) {
        Real sD = si;
        for (int a = 1; a < D; ++a) sD *= si;
        *coverage = psi * sD;
    }
    if (!anySub) return gw;               // no wall particle split: the plain sum (gw == gwSub)
    if (!blend) return gwSub;             // no blend asked: the sub-lattice
    const Real f = wAll > 0 ? wFine / wAll : Real(1);
    return gw + f * (gwSub - gw);
}

} // namespace sph
