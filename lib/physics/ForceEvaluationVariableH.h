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
// Candidates: the cells are sized for the largest support, so a refined particle scanning the
// full (2k+1)^D stencil tests 4x (level 1) to 16x (level 2) as many candidates as it has
// neighbours in 2-D. Each particle i scans instead only the cells that meet the box
// |x - x_i|_inf <= R_i, R_i = max(support_i, reach(cell of x_i)) + skin, where reach(c) is the
// largest support held by any cell within k cells of c (a max filter of the per-cell largest
// support, prepareVariableHScales) and skin = k cellSize - largest support, the grid's margin
// for the particles' move since the sort. A pair interacts when r_ij < max(support_i,
// support_j); j's cell lies within k cells of i's whenever that holds, so reach >= support_j
// and the box holds every partner. The pairs visited, and their order, are those of the full
// stencil: the result is bit-identical, only candidates that fail the cut are skipped.
//
// The time-step quantities are returned normalised to h0 so that the solver's uniform formulae
// give the most restrictive particle: maxAcc = max |a_i| h0/h_i (dt_f = sqrt(h0/maxAcc)),
// maxSound = max c_i h0/h_i, maxMu = max mu_i h0/h_i (dt_cv = h0/(maxSound + maxMu), a lower
// bound of min_i h_i/(c_i + mu_i)).

#include "physics/ArtificialViscosity.h"
#include "physics/DensityDiffusion.h"
#include "physics/ForceEvaluation.h"
#include "physics/LaminarViscosity.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sph {

// The viscosity policy at the pair's smoothing length. Each policy states how it depends on h;
// a policy without an overload here does not compile into the variable-h loop (no silent use
// of the reference h).
inline ArtificialViscosity viscosityAtH(const ArtificialViscosity& v, Real hij) { return {v.alpha, hij}; }
inline LaminarViscosity viscosityAtH(const LaminarViscosity& v, Real) { return v; }

// Per-particle scale factors of the variable-h loop, filled by prepareVariableHScales.
struct VariableHScales {
    std::vector<Real> s;      // h0 / h_i
    std::vector<Real> sF;     // (h0 / h_i)^(D+2): the factor of F
    std::vector<Real> sup2;   // support(h_i)^2
    std::vector<Real> reach2; // per cell: (largest support within k cells)^2
    std::vector<Real> tmp;    // per cell: scratch of the max filter
    Real skin = 0;            // k cellSize - largest support
};

template <int D>
void prepareVariableHScales(const ParticleSet<D>& P, const CellGrid<D>& grid, Real h0, Real support0,
                            VariableHScales& sc) {
    const std::size_t n = P.size();
    sc.s.resize(n);
    sc.sF.resize(n);
    sc.sup2.resize(n);
    Real maxSup2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Real s = h0 / P.h[i];
        Real sF = s * s;
        for (int k = 0; k < D; ++k) sF *= s;
        const Real sup = support0 / s;
        sc.s[i] = s;
        sc.sF[i] = sF;
        sc.sup2[i] = sup * sup;
        maxSup2 = std::max(maxSup2, sup * sup);
    }
    // Per-cell largest support (particles are in cell order), then a separable max filter of
    // half-width k along each axis: reach2[c] = max over the (2k+1)^D cells around c.
    const std::size_t nc = static_cast<std::size_t>(grid.cellCount());
    const std::uint32_t* st = grid.cellStart().data();
    sc.reach2.assign(nc, 0);
    sc.tmp.resize(nc);
    for (std::size_t c = 0; c < nc; ++c) {
        Real m = 0;
        for (std::uint32_t j = st[c]; j < st[c + 1]; ++j) m = std::max(m, sc.sup2[j]);
        sc.reach2[c] = m;
    }
    const int k = grid.cellsPerRadius();
    const int* na = grid.cellsPerAxis();
    std::size_t stride = 1;
    for (int a = 0; a < D; ++a) {
        sc.tmp.swap(sc.reach2);
        const std::int64_t len = na[a];
        const std::size_t str = stride;
        for (std::size_t c = 0; c < nc; ++c) {
            const std::int64_t ca = static_cast<std::int64_t>((c / str) % static_cast<std::size_t>(len));
            const std::int64_t d0 = ca - k > 0 ? -k : -ca;
            const std::int64_t d1 = ca + k < len ? k : len - 1 - ca;
            Real m = 0;
            for (std::int64_t d = d0; d <= d1; ++d)
                m = std::max(m, sc.tmp[static_cast<std::size_t>(static_cast<std::int64_t>(c) + d * static_cast<std::int64_t>(str))]);
            sc.reach2[c] = m;
        }
        stride *= static_cast<std::size_t>(len);
    }
    sc.skin = std::max(Real(0), k * grid.cellSize() - std::sqrt(maxSup2));
}

// Calls fn(begin, end) for the particle range of each stencil row of the cells that meet the
// box |x - xi|_inf <= R, in the order of CellGrid::forEachNeighbourRange (a subset of its cells).
template <int D, class Fn>
inline void forEachRangeWithin(const CellGrid<D>& g, const Vec<D>& xi, Real R, Fn&& fn) {
    const int k = g.cellsPerRadius();
    const int* n = g.cellsPerAxis();
    const std::uint32_t* st = g.cellStart().data();
    int lo[D], hi[D];
    for (int a = 0; a < D; ++a) {
        const int c = g.coord(xi, a);
        const Real xa = xi[g.component(a)];   // a is a grid axis (CellGrid::setSlowAxis)
        lo[a] = std::max(g.coordOf(xa - R, a), c - k);
        hi[a] = std::min(g.coordOf(xa + R, a), c + k);
    }
    if constexpr (D == 2) {
        for (int y = lo[1]; y <= hi[1]; ++y) {
            const std::int64_t row = std::int64_t(y) * n[0];
            fn(st[row + lo[0]], st[row + hi[0] + 1]);
        }
    } else {
        for (int z = lo[2]; z <= hi[2]; ++z)
            for (int y = lo[1]; y <= hi[1]; ++y) {
                const std::int64_t row = (std::int64_t(z) * n[1] + y) * n[0];
                fn(st[row + lo[0]], st[row + hi[0] + 1]);
            }
    }
}

// diffusion's coefficient must be 2 delta (per unit h c): the loop multiplies by h_ij cbar_ij.
template <int D, class Kernel, class Viscosity, class Diffusion>
void evaluateForcesVariableH(const ForceInput<D>& in, const Kernel& kernel, const Viscosity& visc,
                             const Diffusion& diffusion, const VariableHScales& sc, ForceResult<D>& out) {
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
    const Real h0 = in.prm.h;
    const Real eta2OverH2 = in.prm.eta2 / (h0 * h0);
    const Real support0 = kernel.support();
    const Vec<D> g = in.prm.gravity;
    constexpr std::uint8_t fluid = static_cast<std::uint8_t>(ParticleType::fluid);

    Real maxMu = 0, maxAcc2 = 0, maxC = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(max : maxMu, maxAcc2, maxC)
    for (std::size_t i = 0; i < n; ++i) {
        const Vec<D> xi = x[i];
        const Vec<D> vi = v[i];
        const Real rhoi = rho[i];
        const Real pi = p[i];
        const Real ci = cs[i];
        const Real hi = hh[i];
        const Real si = s[i];
        const Real sFi = sF[i];
        const Real sup2i = sup2[i];
        const bool iFluid = type[i] == fluid;
        if (!iFluid && !in.grid.anyMarkedNear(xi)) {  // a dry wall particle: nothing to do
            out.acc[i] = Vec<D>::zero();
            out.drho[i] = 0;
            maxC = std::max(maxC, ci * si);
            continue;
        }
        Vec<D> acc = Vec<D>::zero();
        Real drho = 0;
        Real muI = 0;

        // The same two passes as the uniform loop (ForceEvaluation.h): compaction, then work.
        std::uint32_t batch[kBatch];
        Real batchR2[kBatch];
        int nb = 0;
        auto interact = [&]() {
            for (int q = 0; q < nb; ++q) {
                const std::uint32_t j = batch[q];
                const Real r2 = batchR2[q];
                const bool jFluid = type[j] == fluid;
                const Vec<D> xij = xi - x[j];
                const Real r = std::sqrt(r2);
                const Real sj = s[j];
                const Real Fj = sF[j] * kernel.F(r * sj);                   // grad W(x_ij, h_j) / x_ij
                const Real Fi = sj == si ? Fj : sFi * kernel.F(r * si);     // grad W(x_ij, h_i) / x_ij
                const Vec<D> vij = vi - v[j];
                const Real vDotX = dot(vij, xij);
                const Real mj = m[j];
                drho += mj * vDotX * Fj;
                if (!iFluid) continue;  // DBC wall: continuity only

                const Real hij = Real(0.5) * (hi + hh[j]);
                const Real Fbar = Real(0.5) * (Fi + Fj);
                const Real invR2Eta2 = 1 / (r2 + eta2OverH2 * hij * hij);
                PairContext<D> c{xij, vij, r2, invR2Eta2, Fbar, vDotX, rhoi, rho[j], ci, cs[j], mj};
                acc -= (mj / (rhoi * rho[j]) * (pi * Fj + p[j] * Fi)) * xij;
                viscosityAtH(visc, hij).addAcceleration(c, acc);
                if (jFluid) drho += (hij * Real(0.5) * (ci + cs[j])) * diffusion.rate(c, g);
                const Real mu = std::fabs(hij * vDotX * invR2Eta2);
                muI = std::max(muI, mu);
            }
            nb = 0;
        };
        const Real selfR2 = Real(1e-18) * support0 * support0;
        const Real reach2i = sc.reach2[static_cast<std::size_t>(in.grid.cellOf(xi))];
        const Real Ri = std::sqrt(sup2i > reach2i ? sup2i : reach2i) + sc.skin;
        forEachRangeWithin(in.grid, xi, Ri, [&](std::uint32_t b, std::uint32_t e) {
            for (std::uint32_t j = b; j < e; ++j) {
                const Real r2 = norm2(xi - x[j]);
                batch[nb] = j;
                batchR2[nb] = r2;
                const Real cut2 = sup2i > sup2[j] ? sup2i : sup2[j];
                nb += (r2 < cut2) & (r2 > selfR2) & (iFluid | (type[j] == fluid));
                if (nb == kBatch) interact();
            }
        });
        interact();

        if (iFluid) {
            acc += g;
            maxAcc2 = std::max(maxAcc2, norm2(acc) * si * si);
        }
        maxMu = std::max(maxMu, muI * si);
        maxC = std::max(maxC, ci * si);
        out.acc[i] = acc;
        out.drho[i] = drho;
    }
    out.maxMu = maxMu;
    out.maxAcc = std::sqrt(maxAcc2);
    out.maxSound = maxC;
}

} // namespace sph
