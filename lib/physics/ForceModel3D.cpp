// Instantiates every 3-D policy combination of the pair loop (kept apart from the other
// dimension so that the two compile in parallel).
#include "physics/ForceModelFactory.h"

namespace sph {

template <>
std::unique_ptr<ForceModel<3>> makeForceModel<3>(const Schemes& s, const ViscositySettings& v,
                                                   const PhysicsParameters<3>& prm) {
    return buildForWalls<3>(s, v, prm);
}

} // namespace sph
