#pragma once
// Boundary elements for the INTEGRAL wall condition (issue 3 item 3): wall surfaces cut into
// elements of size at most dp, each with its centre, unit normal from the solid into the
// fluid, area (length in 2-D) and patch (boundary/IntegralElements.h holds the arrays).
//
// Element size = the longest edge (3-D) or the length (2-D):
//   2-D polyline edge of length L -> ceil(L/dp) equal segments;
//   3-D triangle with longest edge L -> uniform barycentric subdivision into k^2 similar
//       triangles, k = ceil(L/dp) (each keeps the parent's orientation);
//   box tank (the `box` wall kind: inner faces min..max, `open` faces left out) -> each
//       inner face a grid of ceil(L_i sqrt(2)/dp) x ceil(L_j sqrt(2)/dp) rectangles split into
//       two triangles (diagonal <= dp), normals into the tank; 2-D: its inner sides as segments.
// Areas add up to the surface area to round-off (tests/geometry/BoundaryElementsTest.cpp).

#include "boundary/IntegralElements.h"
#include "core/Settings.h"
#include "geometry/TriangleSurface.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sph::geometry {

// Appends the elements of one surface; returns the patch index it used (the patch named
// after the surface, added if there is none of that name yet).
std::int32_t appendPolylineElements(const Polyline2D& line, double dp, BoundaryElementSet<2>& out);
std::int32_t appendSurfaceElements(const TriangleSurface& surface, double dp,
                                   BoundaryElementSet<3>& out);

// The inner faces of a box tank minus its open faces (BoxFace bits of core/Settings.h).
template <int D>
std::int32_t appendBoxTankElements(const std::string& name, const Vec<D>& min, const Vec<D>& max,
                                   unsigned openFaces, double dp, BoundaryElementSet<D>& out);

// Elements of every wall of a case whose walls are all `box` walls (throws InputError naming
// preProcessFile for another kind: those come as surfaces through geometry/CaseSurfaces.h).
template <int D>
BoundaryElementSet<D> buildBoxWallElements(const PreProcessSettings& pre,
                                           const std::string& preProcessFile);

// Elements of a list of wall surfaces (patch = surface name, in order).
BoundaryElementSet<2> buildBoundaryElements(const std::vector<Polyline2D>& walls, double dp);
BoundaryElementSet<3> buildBoundaryElements(const std::vector<TriangleSurface>& walls, double dp);

} // namespace sph::geometry
