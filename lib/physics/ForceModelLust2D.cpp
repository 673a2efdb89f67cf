// Instantiates every 2-D policy combination of the pair loop with LUST walls (inert wall
// particles, fictitious stencil particles: boundary/LustFictitious.h).
#include "physics/ForceModelFactory.h"

namespace sph {

template <>
std::unique_ptr<ForceModel<2>> makeLustForceModel<2>(const Schemes& s, const ViscositySettings& v,
                                                       const PhysicsParameters<2>& prm) {
    return buildForceModel<2, LustWalls>(s, v, prm);
}

} // namespace sph
