#pragma once
// The INTEGRAL wall mode of the variable-h pair loop (physics/ForceEvaluationVariableH.h), as
// DbcWalls and LustWalls are for DBC and LUST (boundary/WallModes.h), and what that loop and the
// uniform INTEGRAL loop (physics/ForceEvaluationIntegral.h) read from the boundary pass
// (boundary/IntegralBoundary.h). Kept apart from IntegralBoundary.h so that the variable-h loop's
// DBC and LUST translation units see only these two small types.

#include "core/Config.h"
#include "core/Vec.h"

#include <cstdint>

namespace sph {

// Wall particles are inert (never i, never a partner); each fluid particle's sums are
// renormalised by gamma_i and completed with the surface terms S_i, T_i at its own h_i:
// (acc_i + S_i)/gamma_i + g and (drho_i - rho_i T_i)/gamma_i (Ferrand et al. 2013, eqs. I-9, I-10),
// with the wall-lattice corrections of eqs. I-9w, I-10w at h_i inside the bracket when
// IntegralInput::gradGamma is set (physics/IntegralWallLatticeDefect.h).
struct IntegralWalls {
    static constexpr bool inertWalls = true;
    static constexpr const char* name = "INTEGRAL";
};

// What the INTEGRAL pair loops read, per particle in the current order (walls: gamma 1, 0 terms).
template <int D>
struct IntegralInput {
    const Real* gamma = nullptr;        // gamma_i (clamped to [gammaMin, 1])
    const Vec<D>* surfaceAcc = nullptr; // S_i
    const Real* surfaceDiv = nullptr;   // T_i
    const Real* pOverRho2 = nullptr;    // p_j / rho_j^2 and V_j = m_j / rho_j of every particle,
    const Real* volume = nullptr;       // computed once per evaluation, not once per pair (read by
                                        // the uniform loop; the variable-h loop forms them per pair)
    // The fluid particles of each cell of the particle grid, in the current order: cell c's are
    // fluidIdx[fluidStart[c] .. fluidStart[c + 1]) (the pair loop visits only these).
    const std::uint32_t* fluidStart = nullptr;
    const std::uint32_t* fluidIdx = nullptr;
    // The non-fluid (wall) particles of each cell, in the current order, as packed copies of
    // their positions and volumes V_j = m_j/rho_j: cell c's are wallX[wallStart[c] ..
    // wallStart[c + 1]). Read by the uniform loop's wall-lattice sum G^w_i (eqs. I-9w, I-10w)
    // instead of a scan of every particle of the cells; null unless the boundary was asked for
    // them (IntegralBoundary::setWallLists: only the wall-lattice pressure policy does).
    const std::uint32_t* wallStart = nullptr;
    const Vec<D>* wallX = nullptr;
    const Real* wallVolume = nullptr;
    // grad gamma_i at each particle's own h, for the wall-lattice correction (eqs. I-9w, I-10w)
    // of the variable-h loop; set by its force model (physics/ForceModelVariableHFactory.h) from
    // IntegralBoundary::gradGamma(); null: the symmetric form of eq. I-9.
    const Vec<D>* gradGamma = nullptr;
    // and the largest sub-lattice a coarse wall particle is split into for a refined particle's
    // wall-lattice sum (physics/IntegralWallLatticeDefect.h; 1: the wall lattice as it is)
    int wallLatticeSub = 2;
    // and whether a refined particle blends the plain and the split wall sums by the share of
    // refined fluid between it and the wall (false: the split sum alone)
    bool wallLatticeBlend = true;
};

} // namespace sph
