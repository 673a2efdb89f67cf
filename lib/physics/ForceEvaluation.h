#pragma once
// The pair loop: one pass over the cell-sorted neighbours of every particle computes every
// term of the momentum and continuity equations (WCSPH, as in DualSPHysics):
//   dv_i/dt   = -sum_j m_j (p_i + p_j)/(rho_i rho_j) grad_i W_ij + viscosity + g
//   drho_i/dt =  sum_j m_j v_ij . grad_i W_ij + density diffusion
// This is the uniform-h form of Vacondio et al. (2013) (DESIGN.md section 5). The kernel, the
// viscosity model and the density diffusion are template policies chosen once per case, so
// terms that are off are not in the compiled loop. Wall particles (DBC, Crespo et al. 2007)
// take continuity from their fluid neighbours only; their positions are not integrated.
// The wall mode is a template policy too (boundary/WallModes.h): with LustWalls the wall
// particles are inert and each fluid particle near a wall sums over its LUST fictitious
// particles instead (boundary/LustFictitious.h); the DBC loop is compiled as before.
// Each pair is evaluated once and acts on both particles (below); a viscosity policy must
// therefore be m_j times a term antisymmetric in (i, j), as Monaghan's and the laminar one are.

#include "boundary/LustFictitious.h"
#include "boundary/WallModes.h"
#include "core/ParticleSet.h"
#include "neighbours/CellGrid.h"
#include "neighbours/CellStrips.h"
#include "physics/PairContext.h"
#include "physics/PhysicsParameters.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace sph {

template <int D>
struct ForceResult {
    std::vector<Vec<D>> acc;   // dv/dt
    std::vector<Real> drho;    // drho/dt
    Real maxMu = 0;            // max_ij |h v_ij . x_ij / (r^2 + eta^2)|, for the CFL limit
    Real maxAcc = 0;           // max_i |dv_i/dt| over fluid particles, for the force limit
    Real maxSound = 0;         // max_i c_i
};

template <int D>
struct ForceInput {
    const ParticleSet<D>& particles;
    const std::vector<Real>& p;    // pressure per particle (from the equation of state)
    const std::vector<Real>& c;    // speed of sound per particle
    const CellGrid<D>& grid;
    const PhysicsParameters<D>& prm;
    const LustInput<D>* lust = nullptr;   // LustWalls only: the signed-distance grid and stencil
};

#if defined(__GNUC__)
#define SPH_ALWAYS_INLINE __attribute__((always_inline))
#else
#define SPH_ALWAYS_INLINE
#endif

// Neighbours are processed in batches of this many (any number of neighbours works).
inline constexpr int kBatch = 128;

// Clears the sums of strip s's particles (the zero phase of runCellStrips, CellStrips.h).
template <int D>
inline void clearStripSums(const CellStrips<D>& strips, int s, Vec<D>* acc, Real* drho) {
    const std::uint32_t b = strips.firstParticle(s), e = strips.firstParticle(s + 1);
    for (std::uint32_t i = b; i < e; ++i) {
        acc[i] = Vec<D>::zero();
        drho[i] = 0;
    }
}

// Each pair is evaluated once (Newton's third law): particle i takes its neighbours j > i
// (sorted order) from the forward half of its cell's stencil (CellGrid::forwardRanges) and
// adds the pair's terms to both i and j; every term is antisymmetric (pressure, viscosity,
// the diffusion policies evaluated from each side) or symmetric (continuity), so these are the
// gather form's terms, summed in another order (round-off), for half the pair work
// (docs/performance.md, "Against PySPH"). The scatter to j is made race-free and
// independent of the thread count by strips of cell layers of the last axis, each k layers
// (one search radius) thick: a pair found from strip s has j in strip s or s + 1, so the even
// strips run concurrently, then the odd ones; each strip is one task, in a fixed order inside
// (a domain only a few search radii tall along its last axis therefore uses few threads).
// A particle's sums therefore always take the same terms in the same order, whatever the
// number of threads (tests/cases threads_identical_*). Wall modes: DBC wall particles take
// continuity from their fluid neighbours only (wall-wall pairs carry nothing); LUST walls are
// inert, and each fluid particle adds its fictitious particles once its pair sums are complete.
//
// Cells are those of the sort (the stencil is centred on the cell a particle was sorted into),
// so a particle may have moved at most half the cell skin since the sort (FluidSolver re-sorts
// before the symplectic corrector otherwise).
template <int D, class Kernel, class Viscosity, class Diffusion, class Walls = DbcWalls>
void evaluateForces(const ForceInput<D>& in, const Kernel& kernel, const Viscosity& visc,
                    const Diffusion& diffusion, ForceResult<D>& out) {
    const ParticleSet<D>& P = in.particles;
    const std::size_t n = P.size();
    out.acc.resize(n);
    out.drho.resize(n);

    const Vec<D>* x = P.x.data();
    const Vec<D>* v = P.v.data();
    const Real* rho = P.rho.data();
    const Real* m = P.mass.data();
    const std::uint8_t* type = P.type.data();
    const Real* p = in.p.data();
    const Real* cs = in.c.data();
    Vec<D>* acc = out.acc.data();
    Real* drho = out.drho.data();
    const Real support2 = kernel.support() * kernel.support();
    const Real eta2 = in.prm.eta2;
    const Real h = in.prm.h;
    const Vec<D> g = in.prm.gravity;
    constexpr std::uint8_t fluid = static_cast<std::uint8_t>(ParticleType::fluid);
    constexpr bool inertWalls = Walls::inertWalls;
    [[maybe_unused]] LustInput<D> lust{};
    if constexpr (inertWalls) {
        if (!in.lust || !in.lust->field || !in.lust->wallAcc) throw std::logic_error("evaluateForces: LUST input missing");
        lust = *in.lust;
    }
    [[maybe_unused]] const TaitEquationOfState eos{in.prm.rho0, in.prm.gamma, in.prm.B, in.prm.c0};

    const CellGrid<D>& grid = in.grid;
    constexpr int kMaxRanges = 64;
    if (grid.maxForwardRanges() > kMaxRanges) throw std::logic_error("evaluateForces: too many cells per search radius");
    const std::uint32_t* cellStart = grid.cellStart().data();
    const CellStrips<D> stripSet(grid);
    auto firstCell = [&](int s) { return stripSet.firstCell(s); };
    const Real selfR2 = Real(1e-18) * support2;  // exactly coincident particles carry no gradient

    Real maxMu = 0, maxAcc2 = 0, maxC = 0;

    // The pairs of strip s: every particle of its cells with its forward neighbours.
    auto pairsOfStrip = [&](int s) {
        std::uint32_t rb[kMaxRanges], re[kMaxRanges];
        std::uint32_t batch[kBatch];
        Real batchR2[kBatch];
        Real muS = 0;
        const std::int64_t c1 = firstCell(s + 1);
        for (std::int64_t c = firstCell(s); c < c1; ++c) {
            const std::uint32_t b = cellStart[c], e = cellStart[c + 1];
            if (b == e) continue;
            const int nr = grid.forwardRanges(c, rb, re);
            // a DBC wall particle with no fluid cell around it has no pair (its density cannot
            // change); under LUST no wall particle is in the pair loop
            // (asked at the cell's first wall particle: the test reads a stencil of cells)
            int wetCell = -1;
            for (std::uint32_t i = b; i < e; ++i) {
                const bool iFluid = type[i] == fluid;
                if (!iFluid) {
                    if constexpr (inertWalls) continue;
                    if (wetCell < 0) wetCell = grid.anyMarkedAroundCell(c) ? 1 : 0;
                    if (!wetCell) continue;
                }
                const Vec<D> xi = x[i];
                const Vec<D> vi = v[i];
                const Real rhoi = rho[i];
                const Real pi = p[i];
                const Real ci = cs[i];
                const Real mi = m[i];
                Vec<D> accI = Vec<D>::zero();
                Real drhoI = 0;
                Real muI = 0;
                int nb = 0;
                // Two passes: a branch-free scan of the candidate ranges compacts the neighbours
                // inside the support into a small batch (no unpredictable branch per candidate),
                // then the interactions run over the batch, in the same order.
                // (inlined: as a call, the accumulators of i would live in memory)
                auto interact = [&]() SPH_ALWAYS_INLINE {
                    for (int q = 0; q < nb; ++q) {
                        const std::uint32_t j = batch[q];
                        const Real r2 = batchR2[q];
                        const bool jFluid = type[j] == fluid;
                        const Vec<D> xij = xi - x[j];
                        const Vec<D> vij = vi - v[j];
                        const Real F = kernel.F(std::sqrt(r2));
                        const Real vDotX = dot(vij, xij);
                        const Real mj = m[j], rhoj = rho[j], pj = p[j], cj = cs[j];
                        const Real cont = vDotX * F;
                        drhoI += mj * cont;
                        drho[j] += mi * cont;
                        const Real invR2Eta2 = 1 / (r2 + eta2);
                        // The pair's acceleration per unit mass of the partner, once: pressure and
                        // viscosity are m_j times a term antisymmetric in (i, j) (the viscosity
                        // policy is called with m_j = 1), so i gains m_j a and j loses m_i a.
                        const PairContext<D> c{xij, vij, r2, invR2Eta2, F, vDotX, rhoi, rhoj, ci, cj, Real(1)};
                        Vec<D> a = (-((pi + pj) / (rhoi * rhoj) * F)) * xij;
                        visc.addAcceleration(c, a);
                        if (iFluid) accI += mj * a;
                        if (jFluid) acc[j] -= mi * a;
                        if (iFluid && jFluid) {   // density diffusion: fluid pairs only, from each side
                            drhoI += diffusion.rate(PairContext<D>{xij, vij, r2, invR2Eta2, F, vDotX, rhoi, rhoj, ci, cj, mj}, g);
                            drho[j] += diffusion.rate(PairContext<D>{-xij, -vij, r2, invR2Eta2, F, vDotX, rhoj, rhoi, cj, ci, mi}, g);
                        }
                        muI = std::max(muI, std::fabs(h * vDotX * invR2Eta2));
                    }
                    nb = 0;
                };
                // DBC: wall-wall pairs carry nothing; LUST: no wall particle is a neighbour. A DBC
                // fluid particle takes every partner, so its scan does not read the types.
                auto scan = [&](auto partnerMustBeFluid) SPH_ALWAYS_INLINE {
                    const Real s2 = support2, self2 = selfR2;   // in registers, not reloaded
                    for (int r = 0; r < nr; ++r) {
                        const std::uint32_t je = re[r];
                        for (std::uint32_t j = r == 0 ? i + 1 : rb[r]; j < je; ++j) {
                            const Real r2 = norm2(xi - x[j]);
                            batch[nb] = j;
                            batchR2[nb] = r2;
                            bool take = (r2 < s2) & (r2 > self2);
                            if constexpr (decltype(partnerMustBeFluid)::value) take &= type[j] == fluid;
                            nb += take;
                            if (nb == kBatch) interact();
                        }
                    }
                };
                if (iFluid && !inertWalls)
                    scan(std::false_type{});
                else
                    scan(std::true_type{});
                interact();
                acc[i] += accI;
                drho[i] += drhoI;
                muS = std::max(muS, muI);
            }
        }
        return muS;
    };

    // A particle's sums are complete once its strip and the one before have run: then the
    // per-particle terms (LUST's fictitious particles, gravity) and the time-step maxima.
    auto finishStrip = [&](int s, Real& mu, Real& acc2, Real& cmax) {
        const std::uint32_t b = stripSet.firstParticle(s), e = stripSet.firstParticle(s + 1);
        for (std::uint32_t i = b; i < e; ++i) {
            cmax = std::max(cmax, cs[i]);
            if (type[i] != fluid) {
                acc[i] = Vec<D>::zero();   // walls are not integrated
                if constexpr (inertWalls) lust.wallAcc[i] = Vec<D>::zero();
                continue;
            }
            Vec<D> a = acc[i];
            if constexpr (inertWalls) {
                Real dr = drho[i], muI = 0;
                addLustFictitious<D>(lust, i, kernel, visc, eos, eta2, h, x[i], v[i], rho[i], p[i], cs[i], a, dr, muI);
                drho[i] = dr;
                mu = std::max(mu, muI);
            }
            a += g;
            acc2 = std::max(acc2, norm2(a));
            acc[i] = a;
        }
    };
    auto zeroStrip = [&](int s) { clearStripSums(stripSet, s, acc, drho); };

#pragma omp parallel reduction(max : maxMu, maxAcc2, maxC)
    {
        runCellStrips(
            stripSet, zeroStrip, [&](int s) { maxMu = std::max(maxMu, pairsOfStrip(s)); },
            [&](int s) { finishStrip(s, maxMu, maxAcc2, maxC); });
    }
    out.maxMu = maxMu;
    out.maxAcc = std::sqrt(maxAcc2);
    out.maxSound = maxC;
}

} // namespace sph
