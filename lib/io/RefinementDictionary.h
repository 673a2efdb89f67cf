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
//     nearWall: {distanceTo: tank, distance: 0.3, level: 1}   # within 0.3 m of wall patch tank
//     surface:  {freeSurface: true, band: 0.1, level: 1}      # within 0.1 m of the free surface
// distanceTo a body is recognised and refused (resolveRefinementTargets): not implemented in
// this version. Every problem is an InputError naming the file, the line and the key.

#include "core/Settings.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sph {

// nullopt for `enabled: false`. dimension: 2 or 3 (vectors, stencil names).
std::optional<RefinementSettings> readRefinementDict(const std::filesystem::path& file, int dimension);

// Binds every distanceTo region to its wall patch: wallPatches is the state string of that name
// ("name first count xmin ymin zmin xmax ymax zmax" per wall entry, as sphPreProcess writes it),
// bodies the body names of preProcessDict. An unknown name, or a body, is an InputError naming
// file (the refinementDict), the region's line and the key regions.NAME.distanceTo.
void resolveRefinementTargets(RefinementSettings& settings, const std::filesystem::path& file,
                              const std::string& wallPatches, const std::vector<std::string>& bodies);

} // namespace sph
