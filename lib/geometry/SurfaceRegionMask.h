#pragma once
// Start-up geometry of the closed-surface refinement regions (system/refinementDict, kind
// "surface"; docs/variable-resolution.md): the signed distance to the surface sampled on a
// regular grid (adaptivity/RegionMask.h), so that the adapt step asks a plain array and never
// CGAL. 3-D: a closed surface file (STL/OBJ/OFF, read and checked by SurfaceFile.h: missing,
// open or self-intersecting surfaces are InputErrors), signed distance from MeshSolid.h (CGAL
// AABB tree + Side_of_triangle_mesh). 2-D: a simple polygon (counter-clockwise or clockwise;
// self-intersecting or degenerate polygons are InputErrors), signed distance from
// makeLoopSolid. The region's transform (scale, rotate, translate: RefinementRegion::transform,
// as preProcessDict's shapes, SurfaceFile.h transformPoint) is applied to the surface's or
// polygon's points before sampling: the grid is where the region is at t = 0. No CGAL in this
// header.

#include "adaptivity/RegionMask.h"
#include "core/Settings.h"
#include "geometry/Solid.h"

#include <filesystem>
#include <string>
#include <vector>

namespace sph::geometry {

// The signed distance of `solid` at the nodes of a grid of cell `spacing` covering the solid's
// bounds grown by reach + 2 spacing (so that the interpolation is valid out to `reach`);
// mask.reach = reach.
template <int D>
RegionMask regionMaskOfSolid(const Solid<D>& solid, double spacing, double reach);

// Fills `mask` of every surface region of `settings`: spacing (dp/2 in the solver), reach =
// the region's distance + margin (the hysteresis margin the adapter uses). Errors name
// dictFile, the region's line and key regions.NAME.<stl|obj|off|polygon>. A note is appended to
// `notes` per region (grid size), for the log.
void buildSurfaceRegionMasks(RefinementSettings& settings, const std::filesystem::path& dictFile,
                             const std::filesystem::path& caseDir, int dimension, double spacing, double margin,
                             std::vector<std::string>& notes);

} // namespace sph::geometry
