// Instantiates every 2-D policy combination of the pair loop (kept apart from the other
// dimension so that the two compile in parallel).
#include "physics/ForceModelFactory.h"

namespace sph {

template <>
std::unique_ptr<ForceModel<2>> makeForceModel<2>(const Schemes& s, const ViscositySettings& v,
                                                   const PhysicsParameters<2>& prm) {
    return buildForWalls<2>(s, v, prm);
}

} // namespace sph
