#pragma once
// Relaxation of a split or merged particle's smoothing length towards its volume-based value
// (docs/variable-resolution.md, "Smoothing length after splitting and merging").
//
// Splitting sets h_k = alpha h with alpha = 0.9, the minimum of the density error E* of the
// splitting map (SplittingWeights.h); the daughters' spacing is, however, about dp/2 (square
// stencil), so keeping alpha h for life gives h/spacing = 2.3 instead of hOverDp = 1.3 and
// (2.3/1.3)^2 = 3.2 times the neighbours. Vacondio et al. (2013, CMAME) tie h to the particle
// volume, h_i = hOverDp (m_i/rho_i)^(1/D). Here the split keeps the optimal alpha at the instant
// of splitting (where the density-error map applies) and h then relaxes exponentially,
//     h_i(t + dt) = h_T + (h_i(t) - h_T) exp(-dt / tau),   h_T = h0 (m_i / m0)^(1/D),
// with m0 = rho0 dp^D the nominal base mass and h0 = hOverDp dp: h_T is hOverDp times the
// volume side (m_i/rho0)^(1/D) at the reference density. rho0 instead of rho_i: the weakly
// compressible density differs from rho0 by about 1 % (h_T by 0.5 % in 2-D), while rho0 keeps a
// particle of the base mass at exactly h0, so the coarse part of a refined run is the uniform
// scheme and the solver's cell grid (sized by the largest h on the ladder h0 1.05^k) does not
// move with the pressure. tau = kSmoothingLengthRelaxation h0/c0: a few acoustic crossings of a
// kernel, about 25 time steps at Courant number 0.2, short against the flow (the neighbour
// count reaches its steady value within a fraction of a second) and long against the
// step, so the kernel changes smoothly. Particles never split or merged (level 0 and h = h0)
// are left exactly as they are. Coalesced particles (h from zero density error at their
// centre, ParticleCoalescing.h) relax to the h_T of their mass in the same way.
//
// Status: off by default. With refinementDict `smoothingLength: {relax: true}` the solver
// (FluidSolver::advance, through ResolutionAdapter::relaxSmoothingLengths) relaxes every split
// or merged particle after each step towards a graded target (relaxSmoothingLengthsTowards,
// SmoothingLengthGrading.h) instead of h_T above. Measured on the still-water VR1 case
// (docs/variable-resolution.md, "Smoothing length after splitting"): the ungraded h_T above went
// unstable (31 % of sqrt(g H) at 1 s: h jumps by 2 at the region edge); graded with
// |grad h| <= 0.2 it still grows to 10 % by 2.5 s, with 0.1 to 5-7 % by 2 s, with 0.05 to 6 %
// and 7 % pressure error by 5 s (the default, alpha h kept: 2.1 % and 4.6 %), and every graded
// run costs more CPU time per simulated second (cheaper steps, but dt follows the smallest h).

#include "core/ParticleSet.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sph {

// tau in units of h0 / c0.
inline constexpr Real kSmoothingLengthRelaxation = 5;

// One relaxation step of length dt for every fluid particle that has been split or merged.
// Returns the largest |h_T - h| / h0 left after the step (0 when every h is at its target).
template <int D>
Real relaxSmoothingLengths(ParticleSet<D>& P, Real dt, Real tau, Real h0, Real baseMass) {
    constexpr auto fluid = static_cast<std::uint8_t>(ParticleType::fluid);
    const Real decay = std::exp(-dt / tau);
    const Real invMass = 1 / baseMass;
    Real worst = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != fluid) continue;
        const Real hi = P.h[i];
        if (P.level[i] == 0 && hi == h0) continue;   // never split or merged
        const Real hT = h0 * std::pow(P.mass[i] * invMass, Real(1) / D);
        const Real hNew = hT + (hi - hT) * decay;
        P.h[i] = hNew;
        worst = std::max(worst, std::fabs(hNew - hT) / h0);
    }
    return worst;
}

// The same step towards per-particle targets hT (SmoothingLengthGrading.h: the volume h
// graded across resolution interfaces). Only split or merged fluid particles move; mass and
// positions are not touched.
template <int D>
Real relaxSmoothingLengthsTowards(ParticleSet<D>& P, const std::vector<Real>& hT, Real dt, Real tau, Real h0) {
    constexpr auto fluid = static_cast<std::uint8_t>(ParticleType::fluid);
    const Real decay = std::exp(-dt / tau);
    Real worst = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != fluid) continue;
        const Real hi = P.h[i];
        if (P.level[i] == 0 && hi == h0) continue;   // never split or merged
        const Real hNew = hT[i] + (hi - hT[i]) * decay;
        P.h[i] = hNew;
        worst = std::max(worst, std::fabs(hNew - hT[i]) / h0);
    }
    return worst;
}

} // namespace sph
