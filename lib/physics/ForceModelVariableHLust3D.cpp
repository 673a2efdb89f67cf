// Instantiates every 3-D policy combination of the variable-h pair loop with LUST walls (inert
// wall particles, fictitious particles at each particle's own resolution:
// boundary/LustFictitiousVariableH.h), apart from the DBC ones so that they compile in parallel.
#include "physics/ForceModelVariableHFactory.h"

namespace sph {

template <>
std::unique_ptr<ForceModel<3>> makeVariableHLustForceModel<3>(const Schemes& s, const ViscositySettings& v,
                                                               const PhysicsParameters<3>& prm) {
    return buildVariableHForceModel<3, LustWalls>(s, v, prm);
}

} // namespace sph
