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
//     wake:     {distanceTo: cylinder, distance: 0.2, level: 1}  # ... of body cylinder, moving with it
//     surface:  {freeSurface: true, band: 0.1, level: 1}      # within 0.1 m of the free surface
//     zone:     {stl: constant/triSurface/zone.stl, level: 1}  # inside a closed surface (3-D; obj, off too;
//                                                              #   optional distance grows it, motion moves it;
//                                                              #   scale/rotate/translate as preProcessDict's)
//     patch:    {polygon: [[0, 0], [1, 0], [0, 1]], level: 1}  # inside a simple polygon (2-D)
// Every problem is an InputError naming the file, the line and the key.

#include "core/Settings.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sph {

// nullopt for `enabled: false`. dimension: 2 or 3 (vectors, stencil names).
std::optional<RefinementSettings> readRefinementDict(const std::filesystem::path& file, int dimension);

// Binds every distanceTo region to its wall patch or body: wallPatches is the state string of
// that name ("name first count xmin ymin zmin xmax ymax zmax" per wall entry, as sphPreProcess
// writes it), bodyPatches the state string of that name ("name first count" per body), bodies
// the body names of preProcessDict (for the message when the state lacks a body). A body's
// region measures from its particles' centres plus bodySurfaceGap (the solver passes dp/2).
// An unknown name is an InputError naming file (the refinementDict), the region's line, the key
// regions.NAME.distanceTo and the wall patches and bodies the case has.
void resolveRefinementTargets(RefinementSettings& settings, const std::filesystem::path& file,
                              const std::string& wallPatches, const std::vector<std::string>& bodies,
                              const std::string& bodyPatches = {}, double bodySurfaceGap = 0);

} // namespace sph
