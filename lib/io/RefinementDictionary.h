#pragma once
// Reader of system/refinementDict (DESIGN.md section 2; docs/variable-resolution.md):
//   enabled: true
//   maxLevel: 2
//   regions:
//     nearWall: {box: {min: [3.5, 0], max: [4, 1]}, level: 1}
//     sweep:    {box: {...}, level: 1, motion: {type: linear, velocity: [0.2, 0]}}
//     wobble:   {box: {...}, level: 2, motion: {type: sinusoidal, amplitude: [0.1, 0],
//                                               frequency: 0.5, phase: 0}}
//   splitting:  {stencil: hexagonal}     # optional eps, alpha; defaults per stencil
//   coalescing: true
// Region kinds `distanceTo` (a wall patch or body) and `freeSurface` are recognised and
// refused: they are not implemented in this version. Every problem is an InputError naming the
// file, the line and the key.

#include "core/Settings.h"

#include <filesystem>
#include <optional>

namespace sph {

// nullopt for `enabled: false`. dimension: 2 or 3 (vectors, stencil names).
std::optional<RefinementSettings> readRefinementDict(const std::filesystem::path& file, int dimension);

} // namespace sph
