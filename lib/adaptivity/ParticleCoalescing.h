#pragma once
// Particle coalescing (Vacondio et al. 2013): two fluid particles a, b flagged for coarsening
// merge into one particle M with
//   m_M = m_a + m_b,   x_M = (m_a x_a + m_b x_b)/m_M,   v_M = (m_a v_a + m_b v_b)/m_M,
//   rho_M = m_M / (m_a/rho_a + m_b/rho_b)           (the pair's volume is kept),
// so mass, linear momentum and the centre of mass are conserved exactly. h_M is chosen for zero
// density error at x_M: the merged particle's own contribution to the SPH density there equals
// the two originals' contributions,
//   m_M W(0, h_M) = m_a W(|x_M - x_a|, h_a) + m_b W(|x_M - x_b|, h_b),
// and with W(r, h) = h^-D w(r/h) (w = the kernel at h = 1) this is solved in closed form:
//   h_M = [ m_M w(0) / (m_a h_a^-D w(r_a/h_a) + m_b h_b^-D w(r_b/h_b)) ]^(1/D).
//
// Pairing is mutual-nearest matching among the candidates of equal level: each candidate finds
// its nearest candidate within searchRadiusOverH * (h_a + h_b)/2, "nearest" in the symmetric
// metric |x_ab|^2 (1 + 2 |ln(m_a/m_b)|) that prefers equal masses (ties broken by the smaller id),
// and a and b merge when each is the other's nearest. Every candidate's choice reads only the
// positions, so the choices are computed in parallel and the result does not depend on the
// thread count or on the particles' order in memory. A particle merges at most once per call:
// matched particles and merged particles leave the candidate set; up to `rounds` rounds match
// what is left.

#include "core/ParticleSet.h"
#include "core/Settings.h"

#include <cstdint>
#include <vector>

namespace sph {

struct CoalescingOptions {
    KernelType kernel = KernelType::wendlandC2;
    Real searchRadiusOverH = 1.5; // partner within this many (h_a + h_b)/2 (docs/variable-resolution.md)
    int rounds = 3;
    // Level bookkeeping: a level-L particle nominally weighs baseMass / daughters^L. A merged
    // level-L pair becomes level L-1 once its mass reaches levelUpFraction of that nominal mass
    // (two merges per level with the square stencil's 4 equal daughters, more with unequal ones).
    Real baseMass = 0;
    int daughters = 4;
    Real levelUpFraction = 0.75;
};

struct CoalescingResult {
    std::size_t pairs = 0;        // merges done
};

// Merges flagged fluid particles (candidate[i] != 0) in pairs as above. The merged particle
// takes the slot of the pair member with the smaller index and a new id from nextId (advanced);
// the other member is removed and the set compacted in order.
template <int D>
CoalescingResult coalesceParticles(ParticleSet<D>& P, const std::vector<std::uint8_t>& candidate,
                                   const CoalescingOptions& options, std::int64_t& nextId);

// h_M of a merged pair from zero density error at x_M (formula above), for tests and reuse.
template <int D>
Real coalescedSmoothingLength(KernelType kernel, const Vec<D>& xM, Real mM, const Vec<D>& xa, Real ma, Real ha,
                              const Vec<D>& xb, Real mb, Real hb);

} // namespace sph
