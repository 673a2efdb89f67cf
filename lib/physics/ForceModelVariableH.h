#pragma once
// The force model of a case with variable resolution (system/refinementDict enabled): the
// variable-h pair loop (ForceEvaluationVariableH.h) with the same kernel x viscosity x
// diffusion policies as the uniform model. A uniform case never builds it, so it keeps the
// uniform fast path.

#include "physics/ForceModel.h"

namespace sph {

// support() of the returned model is the kernel support at the reference h = prm.h; the cell
// grid must be sized for the largest h in the particle set.
template <int D>
std::unique_ptr<ForceModel<D>> makeVariableHForceModel(const Schemes& schemes, const ViscositySettings& viscosity,
                                                       const PhysicsParameters<D>& prm);

// The LUST wall mode's instantiations (ForceModelVariableHLust2D.cpp, ForceModelVariableHLust3D.cpp);
// makeVariableHForceModel dispatches to it for boundary: lust (INTEGRAL is refused: no model).
template <int D>
std::unique_ptr<ForceModel<D>> makeVariableHLustForceModel(const Schemes& schemes, const ViscositySettings& viscosity,
                                                           const PhysicsParameters<D>& prm);

} // namespace sph
