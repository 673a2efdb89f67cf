#pragma once
// The pair loop of the INTEGRAL (semi-analytical) wall condition (Ferrand et al. 2013, IJNMF
// 71:446; docs/formulation.md eqs. I-9, I-10; docs/boundary-conditions.md "INTEGRAL"). Wall
// particles are inert (as under LUST): they are neither i nor j. For a fluid particle i, with
// gamma_i and the boundary surface terms S_i, T_i of boundary/IntegralBoundary.h,
//   dv_i/dt   = (1/gamma_i) [ -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij + S_i
//                             + viscosity_i ] + g                                  (I-9)
//   drho_i/dt = (1/gamma_i) [ rho_i sum_j (m_j/rho_j) v_ij . grad_i W_ij - rho_i T_i
//                             + density diffusion_i ]                              (I-10)
// The symmetric pressure form (p_i/rho_i^2 + p_j/rho_j^2) is the one whose surface term
// cancels a uniform pressure exactly in the continuum (docs/formulation.md, I-9); on a lattice
// only where sum_j V_j grad W_ij = grad gamma_i, so the Pressure policy
// (physics/IntegralPressureForm.h) may add inside the bracket the wall lattice's zero-order
// error for the particle's own pressure, -w_i (2 p_i/rho_i)(G^w_i + grad gamma_i), G^w_i the
// wall particles' sum of V_j grad W_ij (I-9w, the default), and to the continuity bracket the
// same defect for the particle's own velocity, + w_i rho_i v_i . (G^w_i + grad gamma_i)
// (I-10w). The walls are free-slip: the
// viscosity acts between fluid particles only (no wall shear term), renormalised by 1/gamma_i.
// The DBC and LUST loops (physics/ForceEvaluation.h) are untouched: this loop is only compiled
// into the INTEGRAL force models (physics/ForceModelIntegral*.cpp).

#include "boundary/IntegralBoundary.h"
#include "neighbours/CellStrips.h"
#include "physics/ForceEvaluation.h"
#include "physics/IntegralPressureForm.h"
#include "physics/IntegralWallLatticeSum.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace sph {

// Each pair is evaluated once and acts on both particles, with the strip scheme of the DBC loop
// (physics/ForceEvaluation.h, evaluateForces: forward half-stencil, even strips then odd strips,
// so the sums are race-free and independent of the thread count): the pressure and viscosity
// terms are m_j times a term antisymmetric in (i, j), the continuity term V_j v_ij.grad W_ij
// is symmetric up to the partner's volume, and the diffusion policies are evaluated from each
// side. The raw sums drho_i = rho_i sum_j V_j v_ij.grad W_ij + diffusion_i and acc_i are
// completed per particle once its strip and the one before have run: (acc_i + S_i)/gamma_i + g
// and (drho_i - rho_i T_i)/gamma_i. (The gather form of this loop, one pass per particle over
// all its neighbours, cost 46 % of a 2-D dam break step: docs/performance.md.)
// Pressure (physics/IntegralPressureForm.h): IntegralWallLatticePressure completes acc_i (p_i > 0)
// and drho_i of a fluid particle with grad gamma_i != 0 with its wall-lattice corrections (eqs.
// I-9w, I-10w),
// summed over the wall particles of its stencil when the particle is finished (a gather that
// reads positions only: race-free), from the boundary pass's per-cell wall lists
// (physics/IntegralWallLatticeSum.h; IntegralBoundary::setWallLists); gradGamma: grad gamma_i of
// the boundary pass, in the current order. IntegralSymmetricPressure does not read it (it may be null).
template <int D, class Pressure, class Kernel, class Viscosity, class Diffusion>
void evaluateForcesIntegral(const ForceInput<D>& in, const IntegralInput<D>& wall, const Kernel& kernel,
                            const Viscosity& visc, const Diffusion& diffusion, ForceResult<D>& out,
                            const Vec<D>* gradGamma = nullptr) {
    const ParticleSet<D>& P = in.particles;
    const std::size_t n = P.size();
    out.acc.resize(n);
    out.drho.resize(n);
    if constexpr (Pressure::wallLattice) {
        if (!gradGamma) throw std::logic_error("evaluateForcesIntegral: the wall-lattice pressure needs grad gamma");
        if (!wall.wallStart)
            throw std::logic_error("evaluateForcesIntegral: the wall-lattice pressure needs the wall lists (IntegralBoundary::setWallLists)");
    }

    const Vec<D>* x = P.x.data();
    const Vec<D>* v = P.v.data();
    const Real* rho = P.rho.data();
    const Real* m = P.mass.data();
    const std::uint8_t* type = P.type.data();
    const Real* cs = in.c.data();
    const Real* gammaW = wall.gamma;
    const Vec<D>* sAcc = wall.surfaceAcc;
    const Real* sDiv = wall.surfaceDiv;
    const Real* pr2 = wall.pOverRho2;
    const Real* vol = wall.volume;
    Vec<D>* acc = out.acc.data();
    Real* drho = out.drho.data();
    const Real support2 = kernel.support() * kernel.support();
    const Real eta2 = in.prm.eta2;
    const Real h = in.prm.h;
    const Vec<D> g = in.prm.gravity;
    constexpr std::uint8_t fluid = static_cast<std::uint8_t>(ParticleType::fluid);

    const CellGrid<D>& grid = in.grid;
    constexpr int kMaxRanges = 64;
    if (grid.maxForwardRanges() > kMaxRanges)
        throw std::logic_error("evaluateForcesIntegral: too many cells per search radius");
    const CellStrips<D> stripSet(grid);
    auto firstCell = [&](int s) { return stripSet.firstCell(s); };
    const Real selfR2 = Real(1e-18) * support2;   // exactly coincident particles carry no gradient

    Real maxMu = 0, maxAcc2 = 0, maxC = 0;

    // Only fluid particles take part: the boundary pass lists each cell's fluid particles
    // (IntegralInput::fluidStart, fluidIdx), so a cell without fluid is skipped whole and the
    // candidates are read from those lists (the same pairs, in the same order, as a scan of
    // every particle of the cells that skips the walls: the sums are bit for bit the same).
    const std::uint32_t* fStart = wall.fluidStart;
    const std::uint32_t* fIdx = wall.fluidIdx;
    const std::uint32_t* wStart = wall.wallStart;   // wall-lattice pressure only (else null, unread)
    const Vec<D>* wX = wall.wallX;
    const Real* wVol = wall.wallVolume;
    const int kc = grid.cellsPerRadius();
    const int* nAxis = grid.cellsPerAxis();
    // CellGrid::forwardRanges over the fluid lists: the forward half of cell c's stencil, as
    // ranges of fluidIdx (range 0: c's own stencil row from c's first fluid particle).
    auto fluidForwardRanges = [&](std::int64_t c, std::uint32_t* begin, std::uint32_t* end) {
        int cc[D];
        std::int64_t rest = c;
        for (int a = 0; a < D; ++a) {
            cc[a] = static_cast<int>(rest % nAxis[a]);
            rest /= nAxis[a];
        }
        const int x0 = cc[0] - kc > 0 ? cc[0] - kc : 0, x1 = cc[0] + kc < nAxis[0] ? cc[0] + kc : nAxis[0] - 1;
        const int y0 = cc[1] - kc > 0 ? cc[1] - kc : 0, y1 = cc[1] + kc < nAxis[1] ? cc[1] + kc : nAxis[1] - 1;
        const std::int64_t layer = c - (c % (std::int64_t(nAxis[0]) * nAxis[1]));
        int m = 0;
        begin[m] = fStart[c];
        end[m++] = fStart[c - cc[0] + x1 + 1];
        for (int y = cc[1] + 1; y <= y1; ++y) {
            const std::int64_t row = layer + std::int64_t(y) * nAxis[0];
            begin[m] = fStart[row + x0];
            end[m++] = fStart[row + x1 + 1];
        }
        if constexpr (D == 3) {
            const int z1 = cc[2] + kc < nAxis[2] ? cc[2] + kc : nAxis[2] - 1;
            for (int z = cc[2] + 1; z <= z1; ++z)
                for (int y = y0; y <= y1; ++y) {
                    const std::int64_t row = (std::int64_t(z) * nAxis[1] + y) * nAxis[0];
                    begin[m] = fStart[row + x0];
                    end[m++] = fStart[row + x1 + 1];
                }
        } else {
            (void)y0;
        }
        return m;
    };

    // The pairs of strip s: every fluid particle of its cells with its forward fluid neighbours.
    auto pairsOfStrip = [&](int s) {
        std::uint32_t rb[kMaxRanges], re[kMaxRanges];
        std::uint32_t batch[kBatch];
        Real batchR2[kBatch];
        Real muS = 0;
        const std::int64_t c1 = firstCell(s + 1);
        for (std::int64_t c = firstCell(s); c < c1; ++c) {
            const std::uint32_t qb = fStart[c], qe = fStart[c + 1];
            if (qb == qe) continue;   // no fluid in the cell
            const int nr = fluidForwardRanges(c, rb, re);
            for (std::uint32_t qi = qb; qi < qe; ++qi) {
                const std::uint32_t i = fIdx[qi];
                const Vec<D> xi = x[i];
                const Vec<D> vi = v[i];
                const Real rhoi = rho[i];
                const Real pri = pr2[i];
                const Real ci = cs[i];
                const Real mi = m[i];
                const Real voli = vol[i];
                Vec<D> accI = Vec<D>::zero();
                Real drhoI = 0, muI = 0;
                int nb = 0;
                auto interact = [&]() SPH_ALWAYS_INLINE {
                    for (int q = 0; q < nb; ++q) {
                        const std::uint32_t j = batch[q];
                        const Real r2 = batchR2[q];
                        const Vec<D> xij = xi - x[j];
                        const Vec<D> vij = vi - v[j];
                        const Real F = kernel.F(std::sqrt(r2));
                        const Real vDotX = dot(vij, xij);
                        const Real mj = m[j], rhoj = rho[j], cj = cs[j];
                        const Real cont = vDotX * F;
                        drhoI += rhoi * vol[j] * cont;
                        drho[j] += rhoj * voli * cont;
                        const Real invR2Eta2 = 1 / (r2 + eta2);
                        // per unit mass of the partner: i gains m_j a, j loses m_i a
                        const PairContext<D> c{xij, vij, r2, invR2Eta2, F, vDotX, rhoi, rhoj, ci, cj, Real(1)};
                        Vec<D> a = (-((pri + pr2[j]) * F)) * xij;
                        visc.addAcceleration(c, a);
                        accI += mj * a;
                        acc[j] -= mi * a;
                        drhoI += diffusion.rate(PairContext<D>{xij, vij, r2, invR2Eta2, F, vDotX, rhoi, rhoj, ci, cj, mj}, g);
                        drho[j] += diffusion.rate(PairContext<D>{-xij, -vij, r2, invR2Eta2, F, vDotX, rhoj, rhoi, cj, ci, mi}, g);
                        muI = std::max(muI, std::fabs(h * vDotX * invR2Eta2));
                    }
                    nb = 0;
                };
                const Real s2 = support2, self2 = selfR2;   // in registers, not reloaded per candidate
                for (int r = 0; r < nr; ++r) {
                    const std::uint32_t qjb = r == 0 ? qi + 1 : rb[r], qje = re[r];
                    for (std::uint32_t qj = qjb; qj < qje; ++qj) {
                        const std::uint32_t j = fIdx[qj];
                        const Real r2 = norm2(xi - x[j]);
                        batch[nb] = j;
                        batchR2[nb] = r2;
                        nb += (r2 < s2) & (r2 > self2);
                        if (nb == kBatch) interact();
                    }
                }
                interact();
                acc[i] += accI;
                drho[i] += drhoI;
                muS = std::max(muS, muI);
            }
        }
        return muS;
    };

    // A particle's sums are complete once its strip and the one before have run.
    auto finishStrip = [&](int s, Real& acc2Out, Real& cmaxOut) {
        const std::uint32_t b = stripSet.firstParticle(s), e = stripSet.firstParticle(s + 1);
        // the running maxima in registers, not through the references (a store and reload per
        // particle, a dependency chain through memory: 16 % of this step's profile samples)
        Real acc2 = acc2Out, cmax = cmaxOut;
        Vec<D>* const accF = acc;   // and the output pointers (reloaded after each store otherwise)
        Real* const drhoF = drho;
        for (std::uint32_t i = b; i < e; ++i) {
            cmax = std::max(cmax, cs[i]);
            if (type[i] != fluid) {   // inert wall particle
                accF[i] = Vec<D>::zero();
                drhoF[i] = 0;
                continue;
            }
            const Real invGamma = 1 / gammaW[i];
            Vec<D> ai = accF[i] + sAcc[i];
            if constexpr (Pressure::wallLattice) {   // eq. I-9w, near a wall only; 2 p_i/rho_i = 2 rho_i p_i/rho_i^2
                const Vec<D> gg = gradGamma[i];
                if (norm2(gg) > 0 && (pr2[i] > 0 || Pressure::continuity)) {
                    // over the wall lists only (physics/IntegralWallLatticeSum.h: the same sum, bit
                    // for bit, as a scan of every particle of the stencil cells)
                    Real psi;   // the wall particles' coverage, for the guard
                    const Vec<D> gw = wallLatticeSum<D>(grid, wStart, wX, wVol, kernel, support2, x[i], psi);
                    const Vec<D> d = gw + gg;   // minus the wall lattice's defect
                    const Real w = Pressure::weight(psi, gammaW[i]);
                    ai -= d * (w * 2 * rho[i] * std::max(pr2[i], Real(0)));
                    // I-10w: the same defect in the continuity term of the particle's own
                    // velocity, rho_i v_i . (G_i - grad gamma_i) = -rho_i v_i . d
                    if constexpr (Pressure::continuity) drhoF[i] += w * rho[i] * dot(v[i], d);
                }
            }
            const Vec<D> a = ai * invGamma + g;
            acc2 = std::max(acc2, norm2(a));
            accF[i] = a;
            drhoF[i] = (drhoF[i] - rho[i] * sDiv[i]) * invGamma;
        }
        acc2Out = acc2;
        cmaxOut = cmax;
    };
    auto zeroStrip = [&](int s) { clearStripSums(stripSet, s, acc, drho); };

#pragma omp parallel reduction(max : maxMu, maxAcc2, maxC)
    {
        runCellStrips(
            stripSet, zeroStrip, [&](int s) { maxMu = std::max(maxMu, pairsOfStrip(s)); },
            [&](int s) { finishStrip(s, maxAcc2, maxC); });
    }
    out.maxMu = maxMu;
    out.maxAcc = std::sqrt(maxAcc2);
    out.maxSound = maxC;
}

} // namespace sph
