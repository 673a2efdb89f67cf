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
// cancels a uniform pressure exactly (docs/formulation.md, I-9). The walls are free-slip: the
// viscosity acts between fluid particles only (no wall shear term), renormalised by 1/gamma_i.
// The DBC and LUST loops (physics/ForceEvaluation.h) are untouched: this loop is only compiled
// into the INTEGRAL force models (physics/ForceModelIntegral*.cpp).

#include "boundary/IntegralBoundary.h"
#include "physics/ForceEvaluation.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sph {

template <int D, class Kernel, class Viscosity, class Diffusion>
void evaluateForcesIntegral(const ForceInput<D>& in, const IntegralInput<D>& wall, const Kernel& kernel,
                            const Viscosity& visc, const Diffusion& diffusion, ForceResult<D>& out) {
    const ParticleSet<D>& P = in.particles;
    const std::size_t n = P.size();
    out.acc.resize(n);
    out.drho.resize(n);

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
    const Real support2 = kernel.support() * kernel.support();
    const Real eta2 = in.prm.eta2;
    const Real h = in.prm.h;
    const Vec<D> g = in.prm.gravity;
    constexpr std::uint8_t fluid = static_cast<std::uint8_t>(ParticleType::fluid);

    Real maxMu = 0, maxAcc2 = 0, maxC = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(max : maxMu, maxAcc2, maxC)
    for (std::size_t i = 0; i < n; ++i) {
        const Real ci = cs[i];
        maxC = std::max(maxC, ci);
        if (type[i] != fluid) {   // inert wall particle
            out.acc[i] = Vec<D>::zero();
            out.drho[i] = 0;
            continue;
        }
        const Vec<D> xi = x[i];
        const Vec<D> vi = v[i];
        const Real rhoi = rho[i];
        const Real pri = pr2[i];
        Vec<D> acc = Vec<D>::zero();
        Real div = 0, diff = 0, muI = 0;

        std::uint32_t batch[kBatch];
        Real batchR2[kBatch];
        int nb = 0;
        auto interact = [&]() {
            for (int q = 0; q < nb; ++q) {
                const std::uint32_t j = batch[q];
                const Real r2 = batchR2[q];
                const Vec<D> xij = xi - x[j];
                const Real F = kernel.F(std::sqrt(r2));
                const Vec<D> vij = vi - v[j];
                const Real vDotX = dot(vij, xij);
                const Real mj = m[j], rhoj = rho[j];
                div += vol[j] * vDotX * F;
                PairContext<D> c{xij, vij, r2, 1 / (r2 + eta2), F, vDotX, rhoi, rhoj, ci, cs[j], mj};
                acc -= (mj * (pri + pr2[j]) * F) * xij;
                visc.addAcceleration(c, acc);
                diff += diffusion.rate(c, g);
                muI = std::max(muI, std::fabs(h * vDotX * c.invR2Eta2));
            }
            nb = 0;
        };
        const Real selfR2 = Real(1e-18) * support2;
        in.grid.forEachNeighbourRange(xi, [&](std::uint32_t b, std::uint32_t e) {
            for (std::uint32_t j = b; j < e; ++j) {
                const Real r2 = norm2(xi - x[j]);
                batch[nb] = j;
                batchR2[nb] = r2;
                nb += (r2 < support2) & (r2 > selfR2) & (type[j] == fluid);
                if (nb == kBatch) interact();
            }
        });
        interact();

        const Real invGamma = 1 / gammaW[i];
        acc = (acc + sAcc[i]) * invGamma + g;
        maxAcc2 = std::max(maxAcc2, norm2(acc));
        maxMu = std::max(maxMu, muI);
        out.acc[i] = acc;
        out.drho[i] = (rhoi * (div - sDiv[i]) + diff) * invGamma;
    }
    out.maxMu = maxMu;
    out.maxAcc = std::sqrt(maxAcc2);
    out.maxSound = maxC;
}

} // namespace sph
