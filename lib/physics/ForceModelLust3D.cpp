// Instantiates every 3-D policy combination of the pair loop with LUST walls (inert wall
// particles, fictitious stencil particles: boundary/LustFictitious.h).
#include "physics/ForceModelFactory.h"

namespace sph {

template <>
std::unique_ptr<ForceModel<3>> makeLustForceModel<3>(const Schemes& s, const ViscositySettings& v,
                                                       const PhysicsParameters<3>& prm) {
    return buildForceModel<3, LustWalls>(s, v, prm);
}

} // namespace sph
