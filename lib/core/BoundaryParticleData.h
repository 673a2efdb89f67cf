#pragma once
// Normals and distances of the wall particles (docs/preprocessing.md, "Wall normals"):
// what the LUST boundary condition and later wall models need to know about the wall surface
// each wall particle stands for. No file format here (io/BoundaryParticlesFile.h stores it).

#include "core/Config.h"
#include "core/Vec.h"

#include <cstdint>
#include <vector>

namespace sph {

template <int D>
struct BoundaryParticleData {
    std::vector<std::int64_t> id;      // particle id (wall particles get ids 0..nWall-1)
    std::vector<Vec<D>> normal;        // unit outward normal of the nearest wall surface,
                                       // pointing from the solid into the fluid
    std::vector<Real> distance;        // >= 0: distance from the particle centre to that surface

    std::size_t size() const { return id.size(); }
};

} // namespace sph
