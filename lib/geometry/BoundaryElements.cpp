// Boundary elements from wall surfaces (geometry/BoundaryElements.h).
#include "geometry/BoundaryElements.h"

#include "core/InputError.h"
#include "geometry/WallGeometry.h"

#include <algorithm>
#include <cmath>

namespace sph::geometry {

namespace {

// The patch of that name (an entry may come as several surfaces: slices, open tank sides).
std::int32_t newPatch(const std::string& name, std::vector<std::string>& patches) {
    for (std::size_t i = 0; i < patches.size(); ++i)
        if (patches[i] == name) return static_cast<std::int32_t>(i);
    patches.push_back(name);
    return static_cast<std::int32_t>(patches.size() - 1);
}

int pieces(double length, double dp) {
    return std::max(1, static_cast<int>(std::ceil(length / dp - 1e-9)));
}

void checkDp(double dp) {
    if (!(dp > 0)) throw RunError("boundary elements: dp must be positive");
}

} // namespace

std::int32_t appendPolylineElements(const Polyline2D& line, double dp, BoundaryElementSet<2>& out) {
    checkDp(dp);
    const std::int32_t patch = newPatch(line.name, out.patches);
    const std::size_t np = line.points.size();
    const std::size_t nEdges = line.closed ? np : (np > 0 ? np - 1 : 0);
    for (std::size_t e = 0; e < nEdges; ++e) {
        const auto& pa = line.points[e];
        const auto& pb = line.points[(e + 1) % np];
        const Vec2 a{{pa[0], pa[1]}}, b{{pb[0], pb[1]}};
        const int n = pieces(norm(b - a), dp);
        for (int i = 0; i < n; ++i) {
            // End points as fractions of the edge, so neighbouring segments share them exactly.
            const Vec2 s = a + (b - a) * (Real(i) / n);
            const Vec2 t = i + 1 == n ? b : a + (b - a) * (Real(i + 1) / n);
            out.add({s, t}, patch);
        }
    }
    return patch;
}

std::int32_t appendSurfaceElements(const TriangleSurface& surface, double dp,
                                   BoundaryElementSet<3>& out) {
    checkDp(dp);
    const std::int32_t patch = newPatch(surface.name, out.patches);
    auto point = [&](std::uint32_t i) {
        const auto& p = surface.points.at(i);
        return Vec3{{p[0], p[1], p[2]}};
    };
    for (const auto& tri : surface.triangles) {
        const Vec3 a = point(tri[0]), b = point(tri[1]), c = point(tri[2]);
        const double longest = std::max({norm(b - a), norm(c - b), norm(a - c)});
        const int k = pieces(longest, dp);
        // Barycentric lattice P(i, j) = a + (i/k)(b - a) + (j/k)(c - a), i + j <= k.
        auto P = [&](int i, int j) {
            if (i == k) return b;
            if (j == k) return c;
            return a + (b - a) * (Real(i) / k) + (c - a) * (Real(j) / k);
        };
        for (int j = 0; j < k; ++j)
            for (int i = 0; i + j < k; ++i) {
                out.add({P(i, j), P(i + 1, j), P(i, j + 1)}, patch);
                if (i + j + 1 < k) out.add({P(i + 1, j), P(i + 1, j + 1), P(i, j + 1)}, patch);
            }
    }
    return patch;
}

template <int D>
std::int32_t appendBoxTankElements(const std::string& name, const Vec<D>& min, const Vec<D>& max,
                                   unsigned openFaces, double dp, BoundaryElementSet<D>& out) {
    checkDp(dp);
    const std::int32_t patch = newPatch(name, out.patches);
    for (int k = 0; k < D; ++k)
        for (int side = 0; side < 2; ++side) {
            if (openFaces & boxFaceBit(k, side)) continue;
            Vec<D> inward = Vec<D>::zero();
            inward[k] = side == 0 ? 1 : -1;
            const Real plane = side == 0 ? min[k] : max[k];
            if constexpr (D == 2) {
                const int j = 1 - k;
                const int n = pieces(max[j] - min[j], dp);
                for (int i = 0; i < n; ++i) {
                    std::array<Vec<D>, D> v;
                    v[0][k] = v[1][k] = plane;
                    v[0][j] = min[j] + (max[j] - min[j]) * (Real(i) / n);
                    v[1][j] = i + 1 == n ? max[j] : min[j] + (max[j] - min[j]) * (Real(i + 1) / n);
                    // Right-hand normal of a -> b must point into the tank.
                    const Vec<D> t = v[1] - v[0];
                    if (t[1] * inward[0] - t[0] * inward[1] < 0) std::swap(v[0], v[1]);
                    out.add(v, patch);
                }
            } else {
                const int i1 = (k + 1) % 3, i2 = (k + 2) % 3;   // e_i1 x e_i2 = e_k
                const int n1 = pieces((max[i1] - min[i1]) * std::sqrt(2.0), dp);
                const int n2 = pieces((max[i2] - min[i2]) * std::sqrt(2.0), dp);
                auto coord = [&](int axis, int i, int n) {
                    return i == n ? max[axis] : min[axis] + (max[axis] - min[axis]) * (Real(i) / n);
                };
                auto corner = [&](int a, int b) {
                    Vec<D> p;
                    p[k] = plane;
                    p[i1] = coord(i1, a, n1);
                    p[i2] = coord(i2, b, n2);
                    return p;
                };
                for (int b = 0; b < n2; ++b)
                    for (int a = 0; a < n1; ++a) {
                        const Vec<D> p00 = corner(a, b), p10 = corner(a + 1, b),
                                     p11 = corner(a + 1, b + 1), p01 = corner(a, b + 1);
                        if (side == 0) {   // normal +e_k
                            out.add({p00, p10, p11}, patch);
                            out.add({p00, p11, p01}, patch);
                        } else {           // normal -e_k
                            out.add({p00, p11, p10}, patch);
                            out.add({p00, p01, p11}, patch);
                        }
                    }
            }
        }
    return patch;
}

template <int D>
BoundaryElementSet<D> buildBoxWallElements(const PreProcessSettings& pre,
                                           const std::string& preProcessFile) {
    BoundaryElementSet<D> out;
    for (const WallSpec& w : pre.walls) {
        if (w.kind != "box")
            throw InputError(preProcessFile, w.line, "walls." + w.name,
                             "a box wall for boundary elements without surfaces ('" + w.kind +
                                 "' walls need geometry/CaseSurfaces.h)");
        Vec<D> lo, hi;
        for (int k = 0; k < D; ++k) {
            lo[k] = w.box.min[k];
            hi[k] = w.box.max[k];
        }
        appendBoxTankElements<D>(w.name, lo, hi, w.openFaces, pre.dp, out);
    }
    return out;
}

BoundaryElementSet<2> buildBoundaryElements(const std::vector<Polyline2D>& walls, double dp) {
    BoundaryElementSet<2> out;
    for (const Polyline2D& w : walls) appendPolylineElements(w, dp, out);
    return out;
}

BoundaryElementSet<3> buildBoundaryElements(const std::vector<TriangleSurface>& walls, double dp) {
    BoundaryElementSet<3> out;
    for (const TriangleSurface& w : walls) appendSurfaceElements(w, dp, out);
    return out;
}

template std::int32_t appendBoxTankElements<2>(const std::string&, const Vec<2>&, const Vec<2>&,
                                               unsigned, double, BoundaryElementSet<2>&);
template std::int32_t appendBoxTankElements<3>(const std::string&, const Vec<3>&, const Vec<3>&,
                                               unsigned, double, BoundaryElementSet<3>&);
template BoundaryElementSet<2> buildBoxWallElements<2>(const PreProcessSettings&, const std::string&);
template BoundaryElementSet<3> buildBoxWallElements<3>(const PreProcessSettings&, const std::string&);

} // namespace sph::geometry
