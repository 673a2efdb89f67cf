#pragma once
// Solids (geometry/Solid.h) from triangulated surfaces and 2-D polylines, answered by a CGAL
// AABB tree (closest point) and, in 3-D, CGAL::Side_of_triangle_mesh (inside test), so a
// lattice point costs O(log n) in the number of triangles or segments, not O(n).
// CGAL stays inside MeshSolid.cpp.

#include "geometry/Solid.h"
#include "geometry/TriangleSurface.h"

#include <memory>
#include <vector>

namespace sph::geometry {

// A closed, outward oriented triangle surface (geometry/SurfaceFile.h checks files).
std::shared_ptr<const Solid<3>> makeMeshSolid(const TriangleSurface& surface);

// The region bounded by closed loops, counter-clockwise around solid and clockwise around
// holes (the Polyline2D normal rule then points out of the solid everywhere).
std::shared_ptr<const Solid<2>> makeLoopSolid(const std::vector<Polyline2D>& loops);

// An open polyline: the signed distance is negative on its left (the solid side: the normal
// (dy, -dx) of each segment points into the fluid), positive on its right; beyond an end the
// sign follows the end segment's side.
std::shared_ptr<const Solid<2>> makeLineSolid(const Polyline2D& line);

} // namespace sph::geometry
