#pragma once
// One walls / fluid / bodies entry (core/Settings.h ShapeSpec) turned into geometry: the
// solid the particle generator asks (exact for primitives, an AABB tree for surface files)
// and the surface(s) that bound it (geometry/CaseSurfaces.h), with the entry's transform
// applied. Box tanks (walls' `box`) are not shapes: WallGeometry.h's BoxWall handles them.

#include "core/Settings.h"
#include "geometry/Solid.h"
#include "geometry/SurfaceFile.h"
#include "geometry/TriangleSurface.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sph::geometry {

template <int D>
struct ShapeGeometry {
    std::shared_ptr<const Solid<D>> solid;   // null when withSolid is false
    bool openLine = false;                   // 2-D polyline: `solid` is a signed line distance
    std::vector<TriangleSurface> surfaces;   // 3-D
    std::vector<Polyline2D> lines;           // 2-D
    std::vector<std::string> notes;          // orientation repaired, ...
};

// Throws sph::InputError (at `where`) for unreadable or bad surface files, slices that miss,
// self-crossing or zero-area polygons. dp sets the tessellation of primitives.
template <int D>
ShapeGeometry<D> buildShape(const ShapeSpec& spec, Real dp, const std::filesystem::path& caseDir,
                            const EntryContext& where, bool withSolid);

extern template ShapeGeometry<2> buildShape<2>(const ShapeSpec&, Real, const std::filesystem::path&,
                                               const EntryContext&, bool);
extern template ShapeGeometry<3> buildShape<3>(const ShapeSpec&, Real, const std::filesystem::path&,
                                               const EntryContext&, bool);

} // namespace sph::geometry
