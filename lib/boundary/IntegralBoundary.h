#pragma once
// The INTEGRAL (semi-analytical) wall condition at run time (Ferrand et al. 2013, IJNMF 71:446;
// DESIGN.md section 5; docs/boundary-conditions.md section "INTEGRAL"): the boundary pass that
// runs before each pair loop of physics/ForceEvaluationIntegral.h. Built once at start-up from
// constant/boundaryElements (FluidSolver::setIntegralWalls); walls are fixed (u_s = 0).
//
// Per force evaluation, in the solver's current particle order:
//   1. wall pressure of every element s, a Shepard-weighted extrapolation of its fluid
//      neighbours j with the hydrostatic term (docs, "wall pressure"):
//        p_s = max(0, sum_j V_j W_sj (p_j + rho_j g.(x_s - x_j)) / sum_j V_j W_sj),
//        rho_s = rho0 (p_s / B + 1)^(1/gamma)            (the equation of state inverted)
//   2. for every fluid particle i, over the elements within its support (a cell grid over the
//      element centres, built once: the elements do not move; in 3-D per-cell candidate lists,
//      boundary/IntegralElementCells.h, which also serve step 1 as a scatter from the fluid):
//        grad gamma_is (eq. I-7), and the surface terms (eqs. I-9, I-10)
//          S_i = sum_s rho_s (p_i^+/rho_i^2 + p_s/rho_s^2) grad gamma_is,  p_i^+ = max(p_i, 0)
//          T_i = sum_s (u_i - u_s) . grad gamma_is
//   3. gamma_i: exactly (eq. I-4, sum of c_s) on anchor evaluations; in between transported
//      along the particle's path, Ferrand et al.'s d gamma/dt = grad gamma . v integrated with
//      the trapezoidal rule over the displacement since the last evaluation:
//          gamma_i += 0.5 (grad gamma_i^old + grad gamma_i^new) . (x_i^new - x_i^old)
//      (anchorEvery = 1: exact every evaluation; sphFoam anchors every 10 evaluations in 2-D and
//      every 20 in 3-D; c_s of a segment in closed form, gammaDefectSegmentClosed). In 3-D both
//      per-triangle integrals are in closed form
//      (IntegralTriangleClosedForm.h), edge by edge, and an edge shared by two coplanar
//      elements is evaluated once per particle (its value negated for the second element).
// gamma and the transport state are kept by particle id: the cell sort reorders particles
// without telling the boundary.
//
// Variable resolution (docs/boundary-conditions.md "INTEGRAL with variable resolution"): a
// fluid particle whose h_i differs from the kernel's h0 (by more than 1e-12 h0) takes steps 2-3
// at its own h_i, with the closed forms evaluated on the moments scaled to h_i
// (boundary/IntegralKernelAtH.h) and the elements searched within its own support; in step 1
// each neighbour j counts with its own kernel W(x_s - x_j, h_j) and V_j = m_j/rho_j; its
// safeguard distance is dp_i/4 with dp_i = (m_i/rho0)^(1/D). gamma is taken exactly on a
// particle's first evaluation (new ids: the daughters of a split, a merged particle) and
// whenever its h changed since the last one. Particles at h0 take the code path and the
// arithmetic of the uniform pass unchanged.

#include "boundary/IntegralElementCells.h"
#include "boundary/IntegralElements.h"
#include "boundary/IntegralGaussPoints.h"
#include "boundary/IntegralKernel.h"
#include "boundary/IntegralTriangleClosedForm.h"
#include "boundary/IntegralWalls.h"
#include "core/ParticleSet.h"
#include "neighbours/CellGrid.h"
#include "physics/PhysicsParameters.h"

#include <cstdint>
#include <vector>

namespace sph {

template <int D>
class IntegralBoundary {
public:
    // gamma below this is clamped: a particle that reached gamma < 0.1 has crossed a wall
    // (flat wall 1/2, 2-D corner 1/4, 3-D corner 1/8); the clamp keeps 1/gamma finite.
    static constexpr Real gammaMin = Real(0.1);

    // lo, hi: the domain box (the element grid covers it and the elements).
    IntegralBoundary(BoundaryElementSet<D> elements, const Vec<D>& lo, const Vec<D>& hi);

    // The kernel's exact radial moments (set by the force model, which knows the kernel type).
    void setKernel(const IntegralKernel<D>& K);
    void setAnchorEvery(int n) { anchorEvery_ = n < 1 ? 1 : n; }
    // Impermeability safeguard: a fluid particle closer than d0 = dp/4 to a wall element (foot
    // on the element) gets the extra acceleration (c0^2/dp)(1 - d/d0)^2 n (Monaghan 1994's
    // repulsive boundary force, short-ranged). At rest particles sit near dp/2 and never feel
    // it; in a dam break's run-up a few particles reach it (repelledCount()). 0: off.
    void setSafetyDistance(Real d0) { safetyDistance_ = d0; }
    std::size_t repelledCount() const { return repelled_; }   // (particle, evaluation) events so far
    int anchorEvery() const { return anchorEvery_; }
    // Whether update() also lists each cell's wall particles (IntegralInput::wallStart, wallX,
    // wallVolume) for the wall-lattice sum of the uniform pair loop (set by its force model when
    // the pressure policy is IntegralWallLatticePressure; off: nothing of it runs).
    void setWallLists(bool on) { wallLists_ = on; }

    // The boundary pass (steps 1-3 above) for the current particles; p: pressure per particle,
    // grid: the particles' cell grid sorted for the current order.
    const IntegralInput<D>& update(const ParticleSet<D>& P, const std::vector<Real>& p, const CellGrid<D>& grid,
                                   const PhysicsParameters<D>& prm);

    const BoundaryElementSet<D>& elements() const { return e_; }
    const IntegralKernel<D>& kernel() const { return K_; }
    // At the last update, in the order of that update.
    const std::vector<Real>& gamma() const { return gamma_; }
    const std::vector<Vec<D>>& gradGamma() const { return gradGamma_; }
    const std::vector<Real>& elementPressure() const { return pS_; }
    std::size_t nearWallCount() const { return nearWall_; }   // fluid particles with elements in reach
    std::size_t pairCount() const { return pairs_; }          // (particle, element) pairs evaluated
    std::size_t sharedEdgeCount() const { return nSharedEdges_; }   // 3-D: edges of two coplanar elements
    std::size_t sharedReuseCount() const { return sharedReused_; }  // edge values reused, last update

    // What a restart needs to continue bit for bit (state.h5 /extra, docs/output-formats.md):
    // each particle's transport state from the last evaluation (gamma, grad gamma, position and
    // h, and whether it has one) and the evaluation counter that sets the anchor phase.
    struct TransportState {
        std::int64_t evaluations = 0;
        std::vector<Real> gamma, h;
        std::vector<Vec<D>> gradGamma, position;
        std::vector<std::uint8_t> seen;
    };
    // For the particles of the given ids, in that order (never evaluated: seen = 0).
    TransportState transportState(const std::vector<std::int64_t>& ids) const;
    // The inverse, before the first update; throws std::invalid_argument if a size is not ids'.
    void setTransportState(const std::vector<std::int64_t>& ids, const TransportState& s);

private:
    BoundaryElementSet<D> e_;
    Vec<D> lo_, hi_;
    IntegralKernel<D> K_{};
    int nCoef_ = integral::kMaxCoef;         // 2-D closed form: coefficients of W in use
    int nCoefM_ = integral::kMaxCoef - 2;    // 2-D closed-form c_s: coefficients of M / q^2
    integral::TriangleCounts triCounts_{};   // 3-D closed form: coefficients of P and Q in use
    std::vector<Real> elemRadius_;           // largest corner distance from the centre
    std::vector<Real> reach2_;               // (R + elemRadius_)^2: no point of the element within R beyond it
    CellGrid<D> egrid_;                      // over the element centres
    Real egridH_ = 0;                        // the largest h the element grid reaches (h0 1.05^k)
    std::vector<std::uint8_t> atOwnH_;       // per particle: h_i differs from h0 (variable resolution)
    std::vector<IntegralKernel<D>> kernelAtH_;   // per thread: the kernel at the particle's own h
    void buildElementGrid(Real hReach);
    std::vector<std::uint32_t> eOrder_;      // element index of each sorted slot
    // 3-D: the 7-point rule's points of the element of each sorted slot (IntegralGaussPoints.h),
    // in slot order: the element loop reads them in the order it visits the slots
    std::vector<integral::TriangleGaussPoints> gaussPoints_;
    // 3-D, per sorted slot: the element's centre and (R_grid + radius)^2 (1 + 1e-9), R_grid the support
    // the grid reaches (>= every particle's own): a branch-free pre-filter of the slots of a
    // particle's cell list (2-D: none) into candBuf_ (per thread), a superset of those the element
    // loop keeps (it applies its own test after, unchanged), so that they cost no mispredicted branch;
    // the 3-D wall-pressure scatter pre-filters each fluid particle's list (from fluidX_) into the same buffers.
    std::vector<Vec<D>> slotCentre_;
    std::vector<Real> slotReach2_;
    std::vector<std::vector<std::uint32_t>> candBuf_;
    // 3-D: per cell of a grid of half the element grid's cells, the slots whose reach meets the
    // cell, increasing (IntegralElementCells.h): a particle's candidates instead of the 27 cells
    integral::ElementCells ecells_;
    // 3-D wall pressure: the Shepard sums per slot, scattered from the fluid particles
    std::vector<Real> swK_, swpK_;
    // 3-D: edges shared by two coplanar elements (the other element traverses them the other
    // way): edgeId_[3 s + k] numbers edge k of element s (noEdge: not shared). An edge's
    // contribution is computed once per particle and negated for the second element
    // (IntegralTriangleClosedForm.h); per-thread caches keyed by a per-particle tag.
    static constexpr std::uint32_t noEdge = 0xffffffffu;
    std::vector<std::uint32_t> edgeId_;
    // 3-D: the fixed frame of edge k of element s (edgeFrame_[3 s + k], IntegralTriangleClosedForm.h)
    // and whether its anchor point is its end b (else a); the second element of a shared edge
    // takes the first one's frame negated and its anchor, so both see the edge line bit for bit
    // alike (the same orientation test and degeneracy).
    std::vector<integral::EdgeFrame> edgeFrame_;
    std::vector<std::uint8_t> anchorB_;
    std::size_t nSharedEdges_ = 0;
    struct EdgeCache {
        std::vector<std::uint64_t> tag;
        std::vector<Real> w, c;
        std::uint64_t next = 0;
    };
    std::vector<EdgeCache> edgeCache_;
    std::size_t sharedReused_ = 0;
    int anchorEvery_ = 1;
    std::int64_t evaluations_ = 0;

    std::vector<Real> pS_, rhoS_;            // per element
    std::vector<Real> pOverRho2S_;           // per element: p_s / rho_s^2, once per update (the surface term's)
    std::vector<std::uint32_t> fluidStart_, fluidIdx_;   // the fluid particles of each particle cell
    std::vector<Vec<D>> fluidX_;             // 3-D: their positions, in the same order (the pre-filter's)
    bool wallLists_ = false;                 // and the wall particles of each cell (setWallLists)
    std::vector<std::uint32_t> wallStart_;
    std::vector<Vec<D>> wallX_;              // their positions and volumes m/rho, in the same order
    std::vector<Real> wallVol_;
    std::vector<Real> gamma_, div_;          // per particle (current order)
    std::vector<Real> pOverRho2_, volume_;
    std::vector<Vec<D>> gradGamma_, acc_;
    // By particle id: gamma, grad gamma and position at the last evaluation (the transport).
    std::vector<Real> gammaById_, hById_;
    std::vector<Vec<D>> gradById_, xById_;
    std::vector<std::uint8_t> seen_;
    IntegralInput<D> in_;
    std::size_t nearWall_ = 0, pairs_ = 0, repelled_ = 0;
    Real safetyDistance_ = 0, safetyStrength_ = 0;
};

} // namespace sph
