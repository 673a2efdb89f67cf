// Instantiates every 2-D policy combination of the variable-h pair loop (apart from the other
// dimension and from the uniform loop, so that they compile in parallel).
#include "physics/ForceModelVariableHFactory.h"

namespace sph {

template <>
std::unique_ptr<ForceModel<2>> makeVariableHForceModel<2>(const Schemes& s, const ViscositySettings& v,
                                                           const PhysicsParameters<2>& prm) {
    return buildVariableHForceModel<2>(s, v, prm);
}

} // namespace sph
