#pragma once
// <time>/particles.vtp: VTK XML PolyData, binary appended (written with VTK's XML writer),
// point arrays U, p, rho, mass, h, type, id, level (DESIGN.md section 4). Boundary particles
// are in the same file; `type` tells them apart.

#include "core/ParticleSet.h"

#include <filesystem>
#include <string>
#include <vector>

namespace sph {

// A further point array (Float32), e.g. sphPreProcess's wallNormal / wallDistance:
// values.size() = n * components, particle-major.
struct VtpPointArray {
    std::string name;
    int components = 1;
    std::vector<double> values;
};

// p: pressure per particle, same order as particles. extra: further point arrays written
// after the standard ones. Written to a temporary name and renamed.
template <int D>
void writeParticlesVtp(const std::filesystem::path& file, const ParticleSet<D>& particles,
                       const std::vector<Real>& p, const std::vector<VtpPointArray>& extra = {});

} // namespace sph
