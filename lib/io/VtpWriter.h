#pragma once
// <time>/particles.vtp: VTK XML PolyData, binary appended (written with VTK's XML writer),
// point arrays U, p, rho, mass, h, type, id, level (DESIGN.md section 4). Boundary particles
// are in the same file; `type` tells them apart.

#include "core/ParticleSet.h"

#include <filesystem>
#include <vector>

namespace sph {

// p: pressure per particle, same order as particles. Written to a temporary name and renamed.
template <int D>
void writeParticlesVtp(const std::filesystem::path& file, const ParticleSet<D>& particles,
                       const std::vector<Real>& p);

} // namespace sph
