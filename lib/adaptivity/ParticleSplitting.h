#pragma once
// Particle splitting (Feldman & Bonet 2007; Vacondio et al. 2013): a fluid particle
// (x, v, rho, h, m, level) flagged for refinement is replaced by the M daughters of a fixed
// stencil (SplittingStencil.h)
//   x_k = x + eps h dir_k,  v_k = v,  rho_k = rho,  h_k = alpha h,  m_k = lambda_k m,  level + 1,
// with lambda_k minimising the global density error (SplittingWeights.h). Mass is conserved
// because sum lambda_k = 1; linear momentum and the centre of mass because every stencil is
// point-symmetric with equal lambda on opposite directions; angular momentum about any point
// because sum_k m_k (x_k - x) x v = 0 for the same reason (the daughters inherit v, so the
// spin about the mother is zero before and after).

#include "adaptivity/SplittingStencil.h"
#include "adaptivity/SplittingWeights.h"
#include "core/ParticleSet.h"

#include <cstdint>
#include <vector>

namespace sph {

// The default (eps, alpha) per stencil: the minimum of E* over the map with
// m_min/m_max >= 0.1 (docs/variable-resolution.md, "Chosen defaults").
struct SplittingParameters {
    Real eps = 0;
    Real alpha = 0;
};
SplittingParameters defaultSplittingParameters(StencilType type);

// A stencil with its (eps, alpha) and tabulated masses, computed once per run.
struct SplittingPlan {
    SplittingStencil stencil;
    Real eps = 0, alpha = 0;
    std::vector<Real> lambda;   // one per stencil entry, sum 1
    Real Estar = 0;             // the tabulated non-dimensional density error
};
SplittingPlan makeSplittingPlan(StencilType type, Real eps, Real alpha);
SplittingPlan makeSplittingPlan(StencilType type);   // default (eps, alpha)

// Splits every particle i with split[i] != 0 (the caller flags fluid particles only). Daughter 0
// takes the mother's slot, the others are appended in the order of their mothers, so the result
// does not depend on threads. Every daughter gets a new id, nextId, nextId + 1, ... (the caller
// passes one above every id in use; nextId is advanced). Returns the number of mothers split.
template <int D>
std::size_t splitParticles(ParticleSet<D>& P, const std::vector<std::uint8_t>& split, const SplittingPlan& plan,
                           std::int64_t& nextId);

} // namespace sph
