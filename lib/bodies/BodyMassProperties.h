#pragma once
// Mass properties of a rigid body from its closed surface and density (issue 3 item 4):
// volume (area in 2-D), mass, centre of mass and inertia tensor about the centre of mass.
//
// Divergence theorem on simplices: the solid is the signed union of the tetrahedra (3-D) or
// triangles (2-D) joining a reference point o to each surface triangle (edge), so that for a
// simplex with corners o, v_1..v_n (n = D, coordinates relative to o):
//   V       = det(v_1..v_n) / n!
//   int x   = V (sum_k v_k) / (n + 1)
//   int x x^T = V / ((n + 1)(n + 2)) (sum_k v_k v_k^T + (sum_k v_k)(sum_k v_k)^T)
// (the moments of a simplex; equivalent to Mirtich 1996 / Eberly's polyhedral mass properties,
// exact for the polyhedron). Inertia about the centre c: I = rho (tr(S) 1 - S) with
// S = int (x - c)(x - c)^T dV.
// 2-D: per unit depth, `inertia` is the lamina's tensor: Ixx = rho int y^2, Iyy = rho int x^2,
// Izz = rho int (x^2 + y^2) (the polar moment a 2-D rigid body turns with), Ixy = -rho int x y.
//
// core concern (sphCore): plain point and index arrays, no geometry/ or io/ types.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

struct BodyMassProperties {
    int dimension = 3;
    double density = 0;
    double volume = 0;                                 // area per unit depth in 2-D
    double mass = 0;                                   // per unit depth in 2-D
    std::array<double, 3> centre{0, 0, 0};             // z = 0 in 2-D
    std::array<std::array<double, 3>, 3> inertia{};    // about the centre of mass
};

// Closed triangulated surface, triangles counter-clockwise seen from outside. Throws
// sph::RunError naming `name` if the enclosed volume is not positive (inward orientation,
// an open or empty surface) or density <= 0.
BodyMassProperties bodyMassProperties3(const std::string& name,
                                       const std::vector<std::array<double, 3>>& points,
                                       const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                       double density);

// Closed polygon, counter-clockwise (the last point joins the first).
BodyMassProperties bodyMassProperties2(const std::string& name,
                                       const std::vector<std::array<double, 2>>& points,
                                       double density);

// One body made of several closed pieces (2-D slices of a surface, several shells): masses
// and volumes add, the centre is the mass-weighted mean, inertias add after the parallel-axis
// shift to the common centre. Throws sph::RunError if `parts` is empty.
BodyMassProperties combineBodyMassProperties(const std::vector<BodyMassProperties>& parts);

} // namespace sph
