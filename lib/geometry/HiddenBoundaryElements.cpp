#include "geometry/HiddenBoundaryElements.h"

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace sph::geometry {
namespace {

// Crossing-number test (orientation-free) of a point against a closed polygon.
bool insidePolygon(const Polyline2D& l, double x, double y) {
    bool in = false;
    const std::size_t n = l.points.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const auto& a = l.points[i];
        const auto& b = l.points[j];
        if ((a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
    }
    return in;
}

// Winding number of a closed triangle surface about p by solid angles (Van Oosterom &
// Strackee 1983); |w| ~ 1 inside, ~ 0 outside, whatever the orientation.
bool insideSurface(const TriangleSurface& s, const std::array<double, 3>& p) {
    double omega = 0;
    for (const auto& t : s.triangles) {
        std::array<std::array<double, 3>, 3> r;
        std::array<double, 3> len;
        for (int v = 0; v < 3; ++v) {
            for (int k = 0; k < 3; ++k) r[v][k] = s.points[t[v]][k] - p[k];
            len[v] = std::sqrt(r[v][0] * r[v][0] + r[v][1] * r[v][1] + r[v][2] * r[v][2]);
        }
        auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
            return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        };
        const double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                           r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                           r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
        const double den = len[0] * len[1] * len[2] + dot(r[0], r[1]) * len[2] +
                           dot(r[0], r[2]) * len[1] + dot(r[1], r[2]) * len[0];
        omega += 2 * std::atan2(det, den);
    }
    return std::fabs(omega) > 2 * M_PI;   // |w| = |omega| / (4 pi) > 1/2
}

} // namespace

template <int D>
std::size_t removeHiddenElements(BoundaryElementSet<D>& e, const PreProcessSettings& pre,
                                 const CaseSurfaces& surfaces, double dp) {
    const std::size_t n = e.size();
    if (n == 0 || pre.walls.size() < 2) return 0;
    const Real eps = Real(1e-3) * dp;
    std::vector<char> hidden(n, 0);

    for (const WallSpec& w : pre.walls) {
        if (w.kind == "box") {
            for (std::size_t i = 0; i < n; ++i) {
                if (e.patches[std::size_t(e.patch[i])] == w.name) continue;
                const Vec<D> q = e.centre[i] + eps * e.normal[i];
                for (int k = 0; k < D; ++k) {
                    const bool openLo = w.openFaces & (1u << (2 * k));
                    const bool openHi = w.openFaces & (1u << (2 * k + 1));
                    if ((!openLo && q[k] < w.box.min[k]) || (!openHi && q[k] > w.box.max[k])) hidden[i] = 1;
                }
            }
            continue;
        }
        if constexpr (D == 2) {
            for (const Polyline2D& l : surfaces.walls2) {
                if (l.name != w.name || !l.closed || l.points.size() < 3) continue;
                for (std::size_t i = 0; i < n; ++i) {
                    if (hidden[i] || e.patches[std::size_t(e.patch[i])] == w.name) continue;
                    const Vec<D> q = e.centre[i] + eps * e.normal[i];
                    if (insidePolygon(l, q[0], q[1])) hidden[i] = 1;
                }
            }
        } else {
            for (const TriangleSurface& s : surfaces.walls3) {
                if (s.name != w.name || s.triangles.empty()) continue;
                std::array<double, 3> lo, hi;
                lo.fill(std::numeric_limits<double>::infinity());
                hi.fill(-std::numeric_limits<double>::infinity());
                for (const auto& pt : s.points)
                    for (int k = 0; k < 3; ++k) {
                        lo[k] = std::min(lo[k], pt[k]);
                        hi[k] = std::max(hi[k], pt[k]);
                    }
                for (std::size_t i = 0; i < n; ++i) {
                    if (hidden[i] || e.patches[std::size_t(e.patch[i])] == w.name) continue;
                    const Vec<D> q = e.centre[i] + eps * e.normal[i];
                    bool inBox = true;   // the winding number only where it can be inside
                    for (int k = 0; k < 3; ++k) inBox = inBox && q[k] >= lo[k] && q[k] <= hi[k];
                    if (inBox && insideSurface(s, {q[0], q[1], q[2]})) hidden[i] = 1;
                }
            }
        }
    }

    std::size_t kept = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (hidden[i]) continue;
        e.centre[kept] = e.centre[i];
        e.normal[kept] = e.normal[i];
        e.area[kept] = e.area[i];
        e.patch[kept] = e.patch[i];
        e.vertices[kept] = e.vertices[i];
        ++kept;
    }
    e.centre.resize(kept);
    e.normal.resize(kept);
    e.area.resize(kept);
    e.patch.resize(kept);
    e.vertices.resize(kept);
    return n - kept;
}

template std::size_t removeHiddenElements<2>(BoundaryElementSet<2>&, const PreProcessSettings&,
                                             const CaseSurfaces&, double);
template std::size_t removeHiddenElements<3>(BoundaryElementSet<3>&, const PreProcessSettings&,
                                             const CaseSurfaces&, double);

} // namespace sph::geometry
