#pragma once
// <case>/constant/bodies: the mass properties sphPreProcess computed for each body of
// preProcessDict (bodies/BodyMassProperties.h), for the solver. YAML, no extension:
//   dimension: 3
//   bodies:
//     <name>:
//       density: 1200
//       volume: 0.1            # area per unit depth in 2-D
//       mass: 120              # per unit depth in 2-D
//       centre: [x, y, z]      # centre of mass (z = 0 in 2-D)
//       inertia: [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]   # about the centre
// Numbers are written with 17 significant digits (they read back bit-exact).

#include "bodies/BodyMassProperties.h"

#include <filesystem>
#include <string>
#include <vector>

namespace sph {

struct NamedBody {
    std::string name;
    BodyMassProperties properties;
};

// Written to a temporary name and renamed. Throws sph::RunError on failure.
void writeBodiesFile(const std::filesystem::path& file, int dimension,
                     const std::vector<NamedBody>& bodies);

// Throws sph::RunError (naming the file) if it is missing or malformed.
std::vector<NamedBody> readBodiesFile(const std::filesystem::path& file);

} // namespace sph
