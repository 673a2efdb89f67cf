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

#include "boundary/LustFictitious.h"
#include "boundary/WallModes.h"
#include "core/ParticleSet.h"
#include "neighbours/CellGrid.h"
#include "physics/PairContext.h"
#include "physics/PhysicsParameters.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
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

// Neighbours are processed in batches of this many (any number of neighbours works).
inline constexpr int kBatch = 128;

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

    Real maxMu = 0, maxAcc2 = 0, maxC = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(max : maxMu, maxAcc2, maxC)
    for (std::size_t i = 0; i < n; ++i) {
        const Vec<D> xi = x[i];
        const Vec<D> vi = v[i];
        const Real rhoi = rho[i];
        const Real pi = p[i];
        const Real ci = cs[i];
        const bool iFluid = type[i] == fluid;
        // a dry DBC wall particle, or any wall particle under LUST: nothing to do
        if (!iFluid && (inertWalls || !in.grid.anyMarkedNear(xi))) {
            out.acc[i] = Vec<D>::zero();
            out.drho[i] = 0;
            if constexpr (inertWalls) lust.wallAcc[i] = Vec<D>::zero();
            maxC = std::max(maxC, ci);
            continue;
        }
        Vec<D> acc = Vec<D>::zero();
        Real drho = 0;
        Real muI = 0;

        // Two passes per particle: a branch-free scan of the candidate ranges compacts the
        // neighbours inside the support into a small batch (no unpredictable branch per
        // candidate), then the interactions run over the batch, in the same order.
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
                const Real F = kernel.F(r);
                const Vec<D> vij = vi - v[j];
                const Real vDotX = dot(vij, xij);
                const Real mj = m[j];
                drho += mj * vDotX * F;
                if (!iFluid) continue;  // DBC wall: continuity only

                PairContext<D> c{xij, vij, r2, 1 / (r2 + eta2), F, vDotX, rhoi, rho[j], ci, cs[j], mj};
                acc -= (mj * (pi + p[j]) / (rhoi * rho[j]) * F) * xij;
                visc.addAcceleration(c, acc);
                if (jFluid) drho += diffusion.rate(c, g);
                const Real mu = std::fabs(h * vDotX * c.invR2Eta2);
                muI = std::max(muI, mu);
            }
            nb = 0;
        };
        const Real selfR2 = Real(1e-18) * support2;  // i itself (and exactly coincident particles)
        in.grid.forEachNeighbourRange(xi, [&](std::uint32_t b, std::uint32_t e) {
            for (std::uint32_t j = b; j < e; ++j) {
                const Real r2 = norm2(xi - x[j]);
                batch[nb] = j;
                batchR2[nb] = r2;
                // wall-wall pairs carry nothing in DBC: a wall particle keeps fluid neighbours only;
                // under LUST no wall particle is a neighbour
                nb += (r2 < support2) & (r2 > selfR2) & ((iFluid & !inertWalls) | (type[j] == fluid));
                if (nb == kBatch) interact();
            }
        });
        interact();
        if constexpr (inertWalls)
            addLustFictitious<D>(lust, i, kernel, visc, eos, eta2, h, xi, vi, rhoi, pi, ci, acc, drho, muI);

        if (iFluid) {
            acc += g;
            maxAcc2 = std::max(maxAcc2, norm2(acc));
        }
        maxMu = std::max(maxMu, muI);
        maxC = std::max(maxC, ci);
        out.acc[i] = acc;
        out.drho[i] = drho;
    }
    out.maxMu = maxMu;
    out.maxAcc = std::sqrt(maxAcc2);
    out.maxSound = maxC;
}

} // namespace sph
