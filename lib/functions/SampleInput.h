#pragma once
// One sampling instant: the particles, the context, and the bucket grids built on first use
// (shared by all function objects sampling at that instant).

#include "functions/FunctionContext.h"
#include "functions/KernelWeight.h"
#include "functions/ParticleBuckets.h"

#include <cmath>

namespace sph {

template <int D>
class SampleInput {
public:
    SampleInput(const ParticleSet<D>& particles, const FunctionContext& context)
        : P(particles), ctx(context) {
        kernel.type = context.kernel;
    }

    const ParticleSet<D>& P;
    const FunctionContext& ctx;
    KernelWeight<D> kernel;

    const ParticleBuckets<D>& fluid() {
        if (!fluidBuilt_) fluid_.build(P, ParticleType::fluid, kernel.supportOverH());
        fluidBuilt_ = true;
        return fluid_;
    }
    const ParticleBuckets<D>& walls() {
        if (!wallsBuilt_) walls_.build(P, ParticleType::wall, kernel.supportOverH());
        wallsBuilt_ = true;
        return walls_;
    }

    // Tait equation of state, as the solver: p = B ((rho/rho0)^gamma - 1).
    double pressure(double rho) const {
        return ctx.B * (std::pow(rho / ctx.rho0, ctx.gamma) - 1);
    }

    // Particle spacing of particle j (its own h over hOverDp: variable resolution).
    double dpOf(std::size_t j) const { return P.h[j] / ctx.hOverDp; }

private:
    ParticleBuckets<D> fluid_, walls_;
    bool fluidBuilt_ = false, wallsBuilt_ = false;
};

// The Shepard sum S(x) = sum_j W(|x - x_j|, h_j) m_j / rho_j over the particles of `grid`
// (with `accept(j)` filtering them), calling add(j, w_j V_j) for each contributing particle.
template <int D, class Accept, class Add>
double shepardSum(SampleInput<D>& in, const ParticleBuckets<D>& grid, const Vec<D>& x,
                  Accept&& accept, Add&& add) {
    double S = 0;
    const auto& P = in.P;
    const double sOverH = in.kernel.supportOverH();
    grid.forEachCandidate(x, [&](std::uint32_t j) {
        const double r2 = norm2(x - P.x[j]);
        const double s = sOverH * P.h[j];
        if (r2 >= s * s || !accept(j)) return;
        const double wV = in.kernel.W(std::sqrt(r2), P.h[j]) * P.mass[j] / P.rho[j];
        S += wV;
        add(j, wV);
    });
    return S;
}

// Shepard threshold: below half a full kernel support of fluid a point counts as dry (at the
// free surface, in air, or too close to a wall).
inline constexpr double kShepardThreshold = 0.5;

} // namespace sph
