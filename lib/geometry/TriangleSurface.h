#pragma once
// Plain surface descriptions shared by the geometry code (no CGAL in this header, so that
// boundary elements, body mass properties and tests can use them without the CGAL headers).
//
// 3-D: a triangulated surface, triangles oriented counter-clockwise seen from outside the
//      solid it bounds (outward normal = (b - a) x (c - a) / |...|).
// 2-D: a polyline, closed (a polygon, counter-clockwise, so that the outward normal of the
//      edge a -> b is (dy, -dx)/|b - a|, on the right of the direction of travel) or open
//      (a wall line).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sph::geometry {

struct TriangleSurface {
    std::string name;                             // entry name or file, for messages
    std::vector<std::array<double, 3>> points;
    std::vector<std::array<std::uint32_t, 3>> triangles;   // indices into points
};

struct Polyline2D {
    std::string name;
    std::vector<std::array<double, 2>> points;
    bool closed = true;                           // closed: last point joins the first
};

} // namespace sph::geometry
