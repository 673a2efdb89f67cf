#pragma once
// Compile-time wall modes of the pair loop (physics/ForceEvaluation.h). The mode is a template
// argument, so the DBC loop is compiled exactly as before and the LUST loop carries no
// run-time test of the mode in its inner loop.
//   DbcWalls:  wall particles take part in the pair loop (Crespo et al. 2007): they gain
//              density from fluid neighbours, fluid particles feel them as neighbours.
//   LustWalls: wall particles are inert (not in the pair loop as i or j, their state never
//              changes); each fluid particle near a wall sums over its kept fictitious
//              particles instead (boundary/LustFictitious.h).

#include "boundary/WallDistanceField.h"

namespace sph {

struct DbcWalls {
    static constexpr bool inertWalls = false;
    static constexpr const char* name = "DBC";
};

struct LustWalls {
    static constexpr bool inertWalls = true;
    static constexpr const char* name = "LUST";
};

template <int D>
class LustKeptStencil;   // boundary/LustKeptStencil.h

// What the LUST loop reads besides the particles: the signed-distance grid, the stencil
// (boundary/LustStencil.h) and its anchor, the constants of the fictitious particles'
// state, and where it writes each fluid particle's acceleration from its fictitious particles
// (the reaction on the wall: boundary/LustBoundary.h).
template <int D>
struct LustInput {
    const WallDistanceField<D>* field = nullptr;
    const Vec<D>* offset = nullptr;
    int count = 0;
    const LustKeptStencil<D>* kept = nullptr;   // the stencil's solid offsets per lattice node (null: none)
    Vec<D> anchor{};      // a point of the case lattice (a wall particle's position)
    Real dp = 0;
    Real volume = 0;      // dp^D
    Real nearWall = 0;    // kernel support: a particle with phi >= this keeps no stencil point
    Real support2 = 0;    // squared kernel support
    Real selfR2 = 0;      // a fictitious particle on top of x_i carries no gradient: skipped
    Real dMin = 0;        // lower bound of x_iv . n in Takeda's ratio (dp / 4)
    Real rho0 = 0, invGamma = 0, B = 0;
    Vec<D> gravity{};
    Vec<D>* wallAcc = nullptr;   // out, one per particle (zero for walls and particles far from one)
};

} // namespace sph
