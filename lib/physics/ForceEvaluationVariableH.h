#pragma once
// The pair loop with a smoothing length and a mass per particle: the variationally consistent
// WCSPH form of Vacondio et al. (2013, CMAME), as in the seed talk (DESIGN.md section 5;
// equations and their normalisation in docs/formulation.md, "Variable resolution"):
//   drho_i/dt = sum_j m_j v_ij . grad_i W(x_ij, h_j)
//             + sum_j (h_ij cbar_ij) 2 delta psi_ij (x_ji . gradbar_ij)/(r^2 + eta_ij^2) m_j/rho_j
//   dv_i/dt   = -sum_j m_j/(rho_i rho_j) [p_i grad_i W(x_ij, h_j) + p_j grad_i W(x_ij, h_i)]
//             + viscosity with gradbar_ij, h_ij, eta_ij + g,
// gradbar_ij = (grad_i W(x_ij, h_i) + grad_i W(x_ij, h_j))/2, h_ij = (h_i + h_j)/2,
// eta_ij^2 = 0.01 h_ij^2, cbar_ij = (c_i + c_j)/2. Every pair term of the momentum equation is
// antisymmetric in i, j (momentum conserved exactly) and so is the diffusion term's volume flux.
// With uniform h and m every line reduces to the uniform loop of ForceEvaluation.h.
//
// One kernel object at the reference h0 serves every h: a kernel scales as
// W(r, h) = h^-D f(r/h), so F(r, h) = (1/r) dW/dr = (h0/h)^(D+2) F(r h0/h, h0). The loop reads
// s_j = h0/h_j and s_j^(D+2) from two per-particle arrays filled once per evaluation.
// The pair is cut at max(support_i, support_j): each kernel is zero beyond its own support.
// The cell grid must be sized for the largest support in the set (the solver does this).
//
// Each pair is evaluated once and acts on both particles (the uniform loop's schedule: forward
// half-stencil, strips of cell layers; docs/performance.md, "Fifth session").
//
// Candidates: the cells are sized for the largest support, so a refined particle scanning the
// full forward stencil tests 4x (level 1) to 16x (level 2) as many candidates as it has
// neighbours in 2-D. Each particle i scans instead only the cells of its forward stencil that
// meet the box |x - x_i|_inf <= R_i, R_i = max(support_i, reach(cell of i)) + skin, where
// reach(c) bounds the largest support held by any cell within k cells of c (the largest in the
// 3^D blocks of k^D cells around c's block, prepareVariableHScales) and skin = k cellSize - largest support,
// the grid's margin for the particles' move since the sort. A pair interacts when r_ij <
// max(support_i, support_j); j's cell lies within k cells of i's whenever that holds, so
// reach >= support_j and i's box holds j. The pairs visited, and their order, are those of
// the full forward stencil: only candidates that fail the cut are skipped.
//
// The time-step quantities are returned normalised to h0 so that the solver's uniform formulae
// give the most restrictive particle: maxAcc = max |a_i| h0/h_i (dt_f = sqrt(h0/maxAcc)),
// maxSound = max c_i h0/h_i, maxMu = max mu_i h0/h_i (dt_cv = h0/(maxSound + maxMu), a lower
// bound of min_i h_i/(c_i + mu_i)).

#include "boundary/IntegralWalls.h"
#include "boundary/LustFictitiousVariableH.h"
#include "physics/ArtificialViscosity.h"
#include "physics/DensityDiffusion.h"
#include "physics/IntegralPressureForm.h"
#include "physics/IntegralWallLatticeDefect.h"
#include "physics/ForceEvaluation.h"
#include "physics/LaminarViscosity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

namespace sph {

// The viscosity policy at the pair's smoothing length. Each policy states how it depends on h;
// a policy without an overload here does not compile into the variable-h loop (no silent use
// of the reference h).
inline ArtificialViscosity viscosityAtH(const ArtificialViscosity& v, Real hij) { return {v.alpha, hij}; }
inline LaminarViscosity viscosityAtH(const LaminarViscosity& v, Real) { return v; }

// Per-particle scale factors of the variable-h loop, filled by prepareVariableHScales, and the
// candidate reach per block of k^D cells (k = cells per search radius: a block is one largest
// support wide, so every cell within k cells of a cell of block B lies in the 3^D blocks around B).
struct VariableHScales {
    std::vector<Real> s;      // h0 / h_i
    std::vector<Real> sF;     // (h0 / h_i)^(D+2): the factor of F
    std::vector<Real> sup2;   // support(h_i)^2
    std::vector<Real> reach2; // per block: (largest support in the 3^D blocks around it)^2
    std::vector<Real> tmp;    // per block: scratch of the max filter
    Real skin = 0;            // k cellSize - largest support
    int k = 1;
    int cells[3] = {1, 1, 1};    // cells per grid axis
    int blocks[3] = {1, 1, 1};   // blocks per grid axis
    // The block holding cell c (cells numbered axis 0 fastest).
    std::size_t blockOfCell(std::int64_t c, int D) const {
        std::size_t b = 0, stride = 1;
        for (int a = 0; a < D; ++a) {
            const int ca = static_cast<int>(c % cells[a]);
            c /= cells[a];
            b += static_cast<std::size_t>(ca / k) * stride;
            stride *= static_cast<std::size_t>(blocks[a]);
        }
        return b;
    }
};

// Below this many particles the scale arrays are filled on one thread (a parallel region
// costs more than the loop there).
inline constexpr std::size_t kScalesParallelMin = 2000;

template <int D>
void prepareVariableHScales(const ParticleSet<D>& P, const CellGrid<D>& grid, Real h0, Real support0,
                            VariableHScales& sc) {
    const std::size_t n = P.size();
    sc.s.resize(n);
    sc.sF.resize(n);
    sc.sup2.resize(n);
    const std::uint32_t* st = grid.cellStart().data();
    const int k = grid.cellsPerRadius();
    const int* na = grid.cellsPerAxis();
    sc.k = k;
    std::size_t nBlocks = 1;
    for (int a = 0; a < D; ++a) {
        sc.cells[a] = na[a];
        sc.blocks[a] = (na[a] + k - 1) / k;
        nBlocks *= static_cast<std::size_t>(sc.blocks[a]);
    }
    sc.reach2.assign(nBlocks, 0);
    sc.tmp.resize(nBlocks);
    const Real* h = P.h.data();
    Real* s = sc.s.data();
    Real* sF = sc.sF.data();
    Real* sup2 = sc.sup2.data();
    Real maxSup2 = 0, minSup2 = std::numeric_limits<Real>::max();
#pragma omp parallel for schedule(static) if (n >= kScalesParallelMin) reduction(max : maxSup2) reduction(min : minSup2)
    for (std::size_t i = 0; i < n; ++i) {
        const Real si = h0 / h[i];
        Real sFi = si * si;
        for (int d = 0; d < D; ++d) sFi *= si;
        const Real sup = support0 / si;
        s[i] = si;
        sF[i] = sFi;
        sup2[i] = sup * sup;
        maxSup2 = std::max(maxSup2, sup * sup);
        minSup2 = std::min(minSup2, sup * sup);
    }
    // One h for all (a refined case before its first split): no reach exceeds a particle's own
    // support, so reach 0 gives the same candidate boxes, without the filter.
    if (n > 0 && maxSup2 != minSup2) {
        // Largest support per block, one block layer of the last axis per task (particles are
        // in cell order; cells numbered axis 0 fastest).
        const int layersPerBlock = k, blockLayers = sc.blocks[D - 1];
        const std::int64_t layerCells = grid.layerCells();
        Real* bmax = sc.reach2.data();
        const std::size_t blocksPerLayer = nBlocks / static_cast<std::size_t>(blockLayers);
#pragma omp parallel for schedule(static) if (n >= kScalesParallelMin)
        for (int bl = 0; bl < blockLayers; ++bl) {
            Real* out = bmax + static_cast<std::size_t>(bl) * blocksPerLayer;
            const int l1 = std::min((bl + 1) * layersPerBlock, na[D - 1]);
            for (int l = bl * layersPerBlock; l < l1; ++l) {
                const std::int64_t c0 = std::int64_t(l) * layerCells;
                for (std::int64_t q = 0; q < layerCells; ++q) {
                    const std::int64_t c = c0 + q;
                    if (st[c] == st[c + 1]) continue;
                    Real mc = 0;
                    for (std::uint32_t j = st[c]; j < st[c + 1]; ++j) mc = std::max(mc, sup2[j]);
                    // the block within the layer: axes 0 .. D-2 of cell q
                    std::size_t b = 0, stride = 1;
                    std::int64_t rest = q;
                    for (int a = 0; a < D - 1; ++a) {
                        b += static_cast<std::size_t>((rest % na[a]) / k) * stride;
                        rest /= na[a];
                        stride *= static_cast<std::size_t>(sc.blocks[a]);
                    }
                    out[b] = std::max(out[b], mc);
                }
            }
        }
        // separable max filter of half-width 1 block along each axis
        std::size_t str = 1;
        for (int a = 0; a < D; ++a) {
            sc.tmp.swap(sc.reach2);
            const std::int64_t len = sc.blocks[a];
            const std::size_t outerCount = nBlocks / (str * static_cast<std::size_t>(len));
            const Real* src = sc.tmp.data();
            Real* dst = sc.reach2.data();
            for (std::size_t outer = 0; outer < outerCount; ++outer)
                for (std::int64_t ca = 0; ca < len; ++ca) {
                    const std::size_t row = outer * static_cast<std::size_t>(len);
                    Real* o = dst + (row + static_cast<std::size_t>(ca)) * str;
                    const std::int64_t d0 = ca > 0 ? ca - 1 : 0, d1 = ca + 1 < len ? ca + 1 : len - 1;
                    for (std::size_t in = 0; in < str; ++in) o[in] = 0;
                    for (std::int64_t d = d0; d <= d1; ++d) {
                        const Real* from = src + (row + static_cast<std::size_t>(d)) * str;
                        for (std::size_t in = 0; in < str; ++in) o[in] = std::max(o[in], from[in]);
                    }
                }
            str *= static_cast<std::size_t>(len);
        }
    }
    sc.skin = std::max(Real(0), k * grid.cellSize() - std::sqrt(maxSup2));
}

// diffusion's coefficient must be 2 delta (per unit h c): the loop multiplies by h_ij cbar_ij.
// Each pair is evaluated once, as in the uniform loop (ForceEvaluation.h: forward half-stencil,
// strips of cell layers, the same thread-independent order): the pair's terms are
//   continuity  i: m_j v_ij . x_ij F_j,   j: m_i v_ij . x_ij F_i   (F_k = F(r, h_k))
//   pressure    a = -(p_i F_j + p_j F_i)/(rho_i rho_j) x_ij,  i gains m_j a, j loses m_i a
//   viscosity   antisymmetric at h_ij with gradbar (F_i + F_j)/2, per unit partner mass
//   diffusion   the policy's rate from each side, times h_ij cbar_ij
// which are the gather form's terms summed in another order (round-off).
// Wall modes (boundary/WallModes.h), as in the uniform loop: DBC wall particles take continuity
// from their fluid neighbours; with LustWalls the wall particles are inert (never i, never a
// partner) and each fluid particle adds its fictitious particles at its own resolution once its
// pair sums are complete (boundary/LustFictitiousVariableH.h; an unrefined particle: the
// uniform LUST's, to the bit). With IntegralWalls (boundary/IntegralWalls.h; `wall`: the boundary
// pass's output) the wall particles are inert too and the fluid pairs take the INTEGRAL loop's
// forms (physics/ForceEvaluationIntegral.h) with each particle's own terms at its own h, the
// form whose surface terms (taken at h_i by the boundary pass) cancel a uniform pressure:
//   continuity  i: rho_i V_j v_ij . x_ij F_i,   j: rho_j V_i v_ij . x_ij F_j
//   pressure    a = -(p_i/rho_i^2 F_i + p_j/rho_j^2 F_j) x_ij  (antisymmetric; Price 2012's
//               variable-h form without grad-h terms), i gains m_j a, j loses m_i a
// viscosity and diffusion as above; at the finish (acc_i + S_i)/gamma_i + g and
// (drho_i - rho_i T_i)/gamma_i, with, inside the brackets, the wall-lattice corrections of eqs.
// I-9w and I-10w at h_i when wall->gradGamma is set (the force model sets it: the uniform loop's
// default form): d_i = G^w_i(h_i) + grad gamma_i, G^w_i(h_i) the wall particles' sum of
// V_j grad W(x_ij, h_i), for a refined particle blended between the coarse wall particles as they
// are and split into its sub-lattice by the share of refined fluid towards the wall
// (physics/IntegralWallLatticeDefect.h; docs/formulation.md "I-9w and I-10w at h_i"). With uniform
// h and m: the uniform INTEGRAL loop with its default form (round-off).
template <int D, class Kernel, class Viscosity, class Diffusion, class Walls = DbcWalls>
void evaluateForcesVariableH(const ForceInput<D>& in, const Kernel& kernel, const Viscosity& visc,
                             const Diffusion& diffusion, const VariableHScales& sc, ForceResult<D>& out,
                             const IntegralInput<D>* wall = nullptr) {
    const ParticleSet<D>& P = in.particles;
    const std::size_t n = P.size();
    out.acc.resize(n);
    out.drho.resize(n);

    const Vec<D>* x = P.x.data();
    const Vec<D>* v = P.v.data();
    const Real* rho = P.rho.data();
    const Real* m = P.mass.data();
    const Real* hh = P.h.data();
    const std::uint8_t* type = P.type.data();
    const Real* p = in.p.data();
    const Real* cs = in.c.data();
    const Real* s = sc.s.data();
    const Real* sF = sc.sF.data();
    const Real* sup2 = sc.sup2.data();
    const Real* reach2 = sc.reach2.data();
    Vec<D>* acc = out.acc.data();
    Real* drho = out.drho.data();
    const Real h0 = in.prm.h;
    const Real eta2OverH2 = in.prm.eta2 / (h0 * h0);
    const Real support0 = kernel.support();
    const Real skin = sc.skin;
    const Vec<D> g = in.prm.gravity;
    constexpr std::uint8_t fluid = static_cast<std::uint8_t>(ParticleType::fluid);
    constexpr bool inertWalls = Walls::inertWalls;
    constexpr bool lustWalls = std::is_same_v<Walls, LustWalls>;
    constexpr bool integralWalls = std::is_same_v<Walls, IntegralWalls>;
    [[maybe_unused]] LustInput<D> lust{};
    if constexpr (integralWalls) {
        if (!wall || !wall->gamma || !wall->surfaceAcc || !wall->surfaceDiv)
            throw std::logic_error("evaluateForcesVariableH: INTEGRAL input missing");
    }
    if constexpr (lustWalls) {
        if (!in.lust || !in.lust->field || !in.lust->wallAcc) throw std::logic_error("evaluateForcesVariableH: LUST input missing");
        lust = *in.lust;
    }
    [[maybe_unused]] const TaitEquationOfState eos{in.prm.rho0, in.prm.gamma, in.prm.B, in.prm.c0};

    const CellGrid<D>& grid = in.grid;
    constexpr int kMaxRanges = 64;
    if (grid.maxForwardRanges() > kMaxRanges) throw std::logic_error("evaluateForcesVariableH: too many cells per search radius");
    // INTEGRAL: the wall particles' volume (sphPreProcess gives them all rho0 dp^D), for the blend
    // of the wall-lattice sum (physics/IntegralWallLatticeDefect.h); 0: no blend
    [[maybe_unused]] Real volWall = 0;
    if constexpr (integralWalls) {
        if (wall->gradGamma && wall->wallLatticeBlend)
            for (std::size_t k = 0; k < n; ++k)
                if (type[k] != fluid) {
                    volWall = m[k] / rho[k];
                    break;
                }
    }
    const std::uint32_t* cellStart = grid.cellStart().data();
    const CellStrips<D> stripSet(grid);
    const Real selfR2 = Real(1e-18) * support0 * support0;

    Real maxMu = 0, maxAcc2 = 0, maxC = 0;

    auto pairsOfStrip = [&](int st) {
        std::uint32_t rb[kMaxRanges], re[kMaxRanges];
        std::uint32_t batch[kBatch];
        Real batchR2[kBatch];
        Real muS = 0;
        const std::int64_t c1 = stripSet.firstCell(st + 1);
        for (std::int64_t c = stripSet.firstCell(st); c < c1; ++c) {
            const std::uint32_t b = cellStart[c], e = cellStart[c + 1];
            if (b == e) continue;
            int wetCell = -1;   // asked at the cell's first wall particle (a stencil of cells)
            const Real reach2c = reach2[sc.blockOfCell(c, D)];
            for (std::uint32_t i = b; i < e; ++i) {
                const bool iFluid = type[i] == fluid;
                if (!iFluid) {   // a dry DBC wall particle (no fluid cell around): no pair
                    if constexpr (inertWalls) continue;   // LUST: no wall particle in the pair loop
                    if (wetCell < 0) wetCell = grid.anyMarkedAroundCell(c) ? 1 : 0;
                    if (!wetCell) continue;
                }
                const Vec<D> xi = x[i];
                const Vec<D> vi = v[i];
                const Real rhoi = rho[i];
                const Real pi = p[i];
                const Real ci = cs[i];
                const Real mi = m[i];
                const Real hi = hh[i];
                const Real si = s[i];
                const Real sFi = sF[i];
                const Real sup2i = sup2[i];
                Vec<D> accI = Vec<D>::zero();
                Real drhoI = 0;
                int nb = 0;
                auto interact = [&]() SPH_ALWAYS_INLINE {
                    for (int q = 0; q < nb; ++q) {
                        const std::uint32_t j = batch[q];
                        const Real r2 = batchR2[q];
                        const bool jFluid = type[j] == fluid;
                        const Vec<D> xij = xi - x[j];
                        const Vec<D> vij = vi - v[j];
                        const Real r = std::sqrt(r2);
                        const Real sj = s[j];
                        const Real Fj = sF[j] * kernel.F(r * sj);                   // grad W(x_ij, h_j) / x_ij
                        const Real Fi = sj == si ? Fj : sFi * kernel.F(r * si);     // grad W(x_ij, h_i) / x_ij
                        const Real vDotX = dot(vij, xij);
                        const Real mj = m[j], rhoj = rho[j], pj = p[j], cj = cs[j];
                        // INTEGRAL: each particle's own kernel (see above). V_j and p_j/rho_j^2 are
                        // formed here from the pair's values, not read from the boundary pass's
                        // arrays: a new array captured by this lambda changes the DBC and LUST
                        // instantiations' code (round-off, measured), which must stay bit-identical.
                        Vec<D> a;
                        if constexpr (integralWalls) {
                            const Real invRhoi = 1 / rhoi, invRhoj = 1 / rhoj;
                            drhoI += rhoi * (mj * invRhoj) * (vDotX * Fi);
                            drho[j] += rhoj * (mi * invRhoi) * (vDotX * Fj);
                            a = (-(pi * invRhoi * invRhoi * Fi + pj * invRhoj * invRhoj * Fj)) * xij;
                        } else {
                            drhoI += mj * vDotX * Fj;
                            drho[j] += mi * vDotX * Fi;
                        }
                        const Real hij = Real(0.5) * (hi + hh[j]);
                        const Real Fbar = Real(0.5) * (Fi + Fj);
                        const Real invR2Eta2 = 1 / (r2 + eta2OverH2 * hij * hij);
                        // per unit mass of the partner (the viscosity policy with m_j = 1)
                        const PairContext<D> pc{xij, vij, r2, invR2Eta2, Fbar, vDotX, rhoi, rhoj, ci, cj, Real(1)};
                        if constexpr (!integralWalls) a = (-(pi * Fj + pj * Fi) / (rhoi * rhoj)) * xij;
                        viscosityAtH(visc, hij).addAcceleration(pc, a);
                        if (iFluid) accI += mj * a;
                        if (jFluid) acc[j] -= mi * a;
                        if (iFluid && jFluid) {   // density diffusion: fluid pairs only, from each side
                            const Real hc = hij * Real(0.5) * (ci + cj);
                            drhoI += hc * diffusion.rate(PairContext<D>{xij, vij, r2, invR2Eta2, Fbar, vDotX, rhoi, rhoj, ci, cj, mj}, g);
                            drho[j] += hc * diffusion.rate(PairContext<D>{-xij, -vij, r2, invR2Eta2, Fbar, vDotX, rhoj, rhoi, cj, ci, mi}, g);
                        }
                        // the CFL term of each fluid member, normalised to h0 (see the top)
                        const Real sMu = iFluid ? (jFluid && sj > si ? sj : si) : sj;
                        muS = std::max(muS, std::fabs(hij * vDotX * invR2Eta2) * sMu);
                    }
                    nb = 0;
                };
                // the candidate box (see the top): i's support, or the largest support near i
                const Real Ri = std::sqrt(sup2i > reach2c ? sup2i : reach2c) + skin;
                const int nr = grid.forwardRangesWithin(c, xi, Ri, rb, re);
                auto scan = [&](auto partnerMustBeFluid) SPH_ALWAYS_INLINE {
                    const Real self2 = selfR2;
                    for (int r = 0; r < nr; ++r) {
                        const std::uint32_t je = re[r];
                        for (std::uint32_t j = r == 0 ? i + 1 : rb[r]; j < je; ++j) {
                            const Real r2 = norm2(xi - x[j]);
                            batch[nb] = j;
                            batchR2[nb] = r2;
                            const Real cut2 = sup2i > sup2[j] ? sup2i : sup2[j];
                            bool take = (r2 < cut2) & (r2 > self2);
                            if constexpr (decltype(partnerMustBeFluid)::value) take &= type[j] == fluid;
                            nb += take;
                            if (nb == kBatch) interact();
                        }
                    }
                };
                if (iFluid && !inertWalls)
                    scan(std::false_type{});
                else
                    scan(std::true_type{});   // DBC wall: wall-wall pairs carry nothing; LUST: fluid partners only
                interact();
                acc[i] += accI;
                drho[i] += drhoI;
            }
        }
        return muS;
    };

    // A particle's sums are complete once its strip and the one before have run: then LUST's
    // fictitious particles, gravity and the time-step maxima (normalised to h0, see the top).
    auto finishStrip = [&](int st, [[maybe_unused]] Real& mu, Real& acc2, Real& cmax) {
        const std::uint32_t b = stripSet.firstParticle(st), e = stripSet.firstParticle(st + 1);
        for (std::uint32_t i = b; i < e; ++i) {
            cmax = std::max(cmax, cs[i] * s[i]);
            if (type[i] != fluid) {
                acc[i] = Vec<D>::zero();   // walls are not integrated
                if constexpr (lustWalls) lust.wallAcc[i] = Vec<D>::zero();
                continue;
            }
            Vec<D> a = acc[i];
            if constexpr (integralWalls) {   // renormalised by gamma_i with the surface terms at h_i
                const Real invGamma = 1 / wall->gamma[i];
                a = a + wall->surfaceAcc[i];
                Real dr = drho[i];
                // eqs. I-9w, I-10w at h_i (physics/IntegralWallLatticeDefect.h): the wall lattice's
                // defect d_i = G^w_i(h_i) + grad gamma_i(h_i), guarded by w_i, removed for the
                // particle's own pressure (p_i > 0) and velocity, as the uniform loop does
                if (wall->gradGamma) {
                    const Vec<D> gg = wall->gradGamma[i];
                    if (norm2(gg) > 0) {
                        Real psi = 0;
                        const Vec<D> gw = wallLatticeGradientAtH<D>(grid, x, m, rho, type, kernel, x[i], s[i], sF[i],
                                                                    sup2[i], m[i] / rho[i], wall->wallLatticeSub,
                                                                    gg * (-1 / std::sqrt(norm2(gg))), volWall, &psi);
                        const Vec<D> d = gw + gg;
                        const Real w = IntegralWallLatticePressure::weight(psi, wall->gamma[i]);
                        const Real pr2i = p[i] / (rho[i] * rho[i]);
                        a -= d * (w * 2 * rho[i] * std::max(pr2i, Real(0)));
                        dr += w * rho[i] * dot(v[i], d);
                    }
                }
                a = a * invGamma;
                drho[i] = (dr - rho[i] * wall->surfaceDiv[i]) * invGamma;
            }
            if constexpr (lustWalls) {
                // kernel, viscosity and eta^2 at h_i (the uniform loop's prm.eta2 when h_i = h0)
                const Real hi = hh[i];
                const Real eta2i = s[i] == 1 ? in.prm.eta2 : eta2OverH2 * hi * hi;
                Real dr = drho[i], muI = 0;
                addLustFictitiousVariableH<D>(lust, i, kernel, support0, s[i], sF[i], m[i], viscosityAtH(visc, hi), eos,
                                              eta2i, hi, x[i], v[i], rho[i], p[i], cs[i], a, dr, muI);
                drho[i] = dr;
                mu = std::max(mu, muI * s[i]);
            }
            a += g;
            acc2 = std::max(acc2, norm2(a) * s[i] * s[i]);
            acc[i] = a;
        }
    };
    auto zeroStrip = [&](int st) { clearStripSums(stripSet, st, acc, drho); };

#pragma omp parallel reduction(max : maxMu, maxAcc2, maxC)
    {
        runCellStrips(
            stripSet, zeroStrip, [&](int st) { maxMu = std::max(maxMu, pairsOfStrip(st)); },
            [&](int st) { finishStrip(st, maxMu, maxAcc2, maxC); });
    }
    out.maxMu = maxMu;
    out.maxAcc = std::sqrt(maxAcc2);
    out.maxSound = maxC;
}

} // namespace sph
