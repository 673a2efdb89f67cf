#pragma once
// Surface files from constant/triSurface (STL ascii/binary, OBJ, OFF) read through CGAL's
// Polygon Mesh Processing I/O and checked, plus 2-D cuts of a surface at z = const.
// CGAL stays inside SurfaceFile.cpp.

#include "core/Settings.h"
#include "geometry/TriangleSurface.h"

#include <filesystem>
#include <string>
#include <vector>

namespace sph::geometry {

// Where an entry came from, for error messages: "<dictFile>:<line>: key '<key>': ...".
struct EntryContext {
    std::string dictFile;
    int line = 0;
    std::string key;           // e.g. walls.obstacle.stl
};

// Reads `file`, triangulates polygons, and checks it bounds a volume: it must be closed (no
// border edges), free of self-intersections and of degenerate (zero-area) triangles, else
// sph::InputError naming the entry and the file. An inward-oriented surface is reversed and a
// note is appended to `notes`. The result is outward oriented.
TriangleSurface readSurfaceFile(const std::filesystem::path& file, const EntryContext& where,
                                std::vector<std::string>& notes);

// The transform of a ShapeSpec (scale, then rotation, then translation) applied to a point.
Vector3 transformPoint(const ShapeSpec& s, const Vector3& p);
// The same applied to every point of a surface (orientation is kept: scale > 0, rotation).
void transformSurface(const ShapeSpec& s, TriangleSurface& surface);

// The cut of a closed, outward surface with the plane z = zCut: closed loops, oriented
// counter-clockwise around the solid (holes clockwise), so the Polyline2D normal rule points
// out of the solid. Throws InputError (at `where`) if the plane misses the surface.
std::vector<Polyline2D> sliceSurface(const TriangleSurface& surface, double zCut,
                                     const EntryContext& where);

} // namespace sph::geometry
