#pragma once
// A tessellated sphere for the tests: an icosahedron whose faces are split into level^2
// triangles, every vertex pushed onto the sphere (triangles counter-clockwise seen from
// outside). The mesh keeps the icosahedron's symmetry group, so its inertia tensor is exactly
// isotropic; every face is a chord triangle, so the mesh lies between the sphere of radius R
// and the sphere of radius r_in = min distance from the centre to a face plane.

#include "geometry/TriangleSurface.h"

#include <array>
#include <cmath>
#include <map>
#include <utility>

namespace sph::test {

inline geometry::TriangleSurface icosphere(double R, int level, std::array<double, 3> c = {0, 0, 0}) {
    const double t = (1 + std::sqrt(5.0)) / 2;
    std::vector<std::array<double, 3>> v = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0},
                                            {0, -1, t}, {0, 1, t},  {0, -1, -t}, {0, 1, -t},
                                            {t, 0, -1}, {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    const std::vector<std::array<int, 3>> f = {
        {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    geometry::TriangleSurface s;
    s.name = "sphere";
    std::map<std::array<long long, 3>, std::uint32_t> index;   // dedupe shared points
    auto add = [&](std::array<double, 3> p) {
        const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        for (int k = 0; k < 3; ++k) p[k] = p[k] / n;
        const std::array<long long, 3> key{std::llround(p[0] * 1e9), std::llround(p[1] * 1e9),
                                           std::llround(p[2] * 1e9)};
        auto it = index.find(key);
        if (it != index.end()) return it->second;
        const auto id = static_cast<std::uint32_t>(s.points.size());
        s.points.push_back({c[0] + R * p[0], c[1] + R * p[1], c[2] + R * p[2]});
        index.emplace(key, id);
        return id;
    };
    for (const auto& tri : f) {
        const auto& A = v[tri[0]];
        const auto& B = v[tri[1]];
        const auto& C = v[tri[2]];
        auto P = [&](int i, int j) {
            std::array<double, 3> p;
            for (int k = 0; k < 3; ++k)
                p[k] = A[k] + (B[k] - A[k]) * i / level + (C[k] - A[k]) * j / level;
            return add(p);
        };
        for (int j = 0; j < level; ++j)
            for (int i = 0; i + j < level; ++i) {
                s.triangles.push_back({P(i, j), P(i + 1, j), P(i, j + 1)});
                if (i + j + 1 < level) s.triangles.push_back({P(i + 1, j), P(i + 1, j + 1), P(i, j + 1)});
            }
    }
    return s;
}

inline std::array<double, 3> sub(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline std::array<double, 3> crossp(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dotp(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Sum of triangle areas (Heron-free: half the cross product).
inline double meshArea(const geometry::TriangleSurface& s) {
    double A = 0;
    for (const auto& t : s.triangles) {
        const auto n = crossp(sub(s.points[t[1]], s.points[t[0]]), sub(s.points[t[2]], s.points[t[0]]));
        A += 0.5 * std::sqrt(dotp(n, n));
    }
    return A;
}

// Smallest distance from c to a face plane (the inscribed radius of the polyhedron about c).
inline double inRadius(const geometry::TriangleSurface& s, const std::array<double, 3>& c) {
    double r = 1e300;
    for (const auto& t : s.triangles) {
        auto n = crossp(sub(s.points[t[1]], s.points[t[0]]), sub(s.points[t[2]], s.points[t[0]]));
        const double len = std::sqrt(dotp(n, n));
        r = std::min(r, dotp(sub(s.points[t[0]], c), n) / len);
    }
    return r;
}

} // namespace sph::test
