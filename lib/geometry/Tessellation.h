#pragma once
// Primitives as surfaces (geometry/TriangleSurface.h) with pieces of about dp, for boundary
// elements, body mass properties and ParaView (the particles use the exact primitives of
// geometry/Solid.h). Orientation as TriangleSurface.h: normals out of the solid; tanks
// (inner faces of a box wall) have their normals into the tank, where the fluid is.

#include "core/Config.h"
#include "geometry/TriangleSurface.h"

#include <array>
#include <string>
#include <vector>

namespace sph::geometry {

using P3 = std::array<double, 3>;
using P2 = std::array<double, 2>;

// A solid box (inward = false) or a tank's inner faces (inward = true, open faces left out:
// BoxFace bits of core/Settings.h), each face a grid of about dp squares (two triangles each).
TriangleSurface tessellateBox(const P3& min, const P3& max, Real dp, bool inward, unsigned openFaces,
                              const std::string& name);
// Latitude-longitude sphere, edges of about dp.
TriangleSurface tessellateSphere(const P3& centre, Real radius, Real dp, const std::string& name);
// Closed cylinder (mantle and two capped discs), edges of about dp.
TriangleSurface tessellateCylinder(const P3& p1, const P3& p2, Real radius, Real dp, const std::string& name);

// 2-D: a rectangle (counter-clockwise), or a tank's inner edges (clockwise, so the normals
// point into the tank) split into open chains where faces are open.
std::vector<Polyline2D> tessellateRectangle(const P2& min, const P2& max, Real dp, bool inward,
                                            unsigned openFaces, const std::string& name);
// Counter-clockwise regular polygon with edges of about dp.
Polyline2D tessellateCircle(const P2& centre, Real radius, Real dp, const std::string& name);
// Every edge cut into ceil(length / dp) equal pieces (the shape is unchanged).
Polyline2D subdivide(const Polyline2D& p, Real dp);

// Signed area of a closed polyline (> 0 counter-clockwise) and enclosed volume of a closed
// outward surface (divergence theorem), for checks and tests.
double signedArea(const Polyline2D& p);
double enclosedVolume(const TriangleSurface& s);

} // namespace sph::geometry
