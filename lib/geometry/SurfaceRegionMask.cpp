#include "geometry/SurfaceRegionMask.h"

#include "core/InputError.h"
#include "geometry/MeshSolid.h"
#include "geometry/SurfaceFile.h"
#include "geometry/TriangleSurface.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sph::geometry {

namespace {

// Beyond this many nodes (512 MiB of floats) the grid is refused rather than allocated: a
// region that large is better given as a box.
constexpr double kMaxNodes = double(1u << 27);

double cross(const std::array<double, 2>& o, const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

bool onSegment(const std::array<double, 2>& p, const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) && std::min(a[1], b[1]) <= p[1] &&
           p[1] <= std::max(a[1], b[1]);
}

// Closed segments ab and cd meet (crossing, touching or overlapping).
bool segmentsMeet(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c,
                  const std::array<double, 2>& d) {
    const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
    return (d1 == 0 && onSegment(a, c, d)) || (d2 == 0 && onSegment(b, c, d)) || (d3 == 0 && onSegment(c, a, b)) ||
           (d4 == 0 && onSegment(d, a, b));
}

// A simple polygon, counter-clockwise (makeLoopSolid's convention), or an InputError at `where`.
Polyline2D simplePolygon(const std::vector<Vector3>& pts, const EntryContext& where) {
    auto fail = [&](const std::string& what) { throw InputError(where.dictFile, where.line, where.key, what); };
    Polyline2D p;
    p.name = where.key;
    p.closed = true;
    for (const auto& q : pts) p.points.push_back({q[0], q[1]});
    const std::size_t n = p.points.size();
    if (n < 3) fail("a polygon of at least 3 points");
    double area2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const auto& a = p.points[i];
        const auto& b = p.points[(i + 1) % n];
        if (a == b) fail("a polygon without repeated consecutive points (point " + std::to_string(i + 1) + ")");
        area2 += a[0] * b[1] - b[0] * a[1];
    }
    // Non-adjacent edges must not meet: the signed distance's sign (pseudo-normals) is only
    // right for a simple polygon. O(n^2) is fine for the hand-written polygons of a dictionary.
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if (adjacent) continue;
            if (segmentsMeet(p.points[i], p.points[(i + 1) % n], p.points[j], p.points[(j + 1) % n]))
                fail("a simple polygon (edges must not cross or touch), but edge " + std::to_string(i + 1) + " and edge " +
                     std::to_string(j + 1) + " meet");
        }
    if (area2 == 0) fail("a polygon that encloses an area (its points are collinear)");
    if (area2 < 0) std::reverse(p.points.begin(), p.points.end());
    return p;
}

} // namespace

template <int D>
RegionMask regionMaskOfSolid(const Solid<D>& solid, double spacing, double reach) {
    RegionMask m;
    m.dimension = D;
    m.spacing = spacing;
    m.reach = reach;
    const Bounds<D> b = solid.bounds();
    const double pad = reach + 2 * spacing;
    double nodes = 1;
    for (int a = 0; a < D; ++a) {
        m.origin[a] = b.min[a] - pad;
        m.count[a] = int(std::ceil((b.max[a] + pad - m.origin[a]) / spacing)) + 1;
        nodes *= m.count[a];
    }
    if (nodes > kMaxNodes)
        throw std::invalid_argument("regionMaskOfSolid: " + std::to_string(nodes) + " nodes");
    m.distance.resize(m.nodes());
    Vec<D> x;
    std::size_t idx = 0;
    for (int k = 0; k < m.count[2]; ++k)
        for (int j = 0; j < m.count[1]; ++j)
            for (int i = 0; i < m.count[0]; ++i) {
                const int c[3] = {i, j, k};
                for (int a = 0; a < D; ++a) x[a] = m.origin[a] + c[a] * spacing;
                m.distance[idx++] = float(solid.nearest(x).signedDistance);
            }
    return m;
}

template RegionMask regionMaskOfSolid<2>(const Solid<2>&, double, double);
template RegionMask regionMaskOfSolid<3>(const Solid<3>&, double, double);

void buildSurfaceRegionMasks(RefinementSettings& settings, const std::filesystem::path& dictFile,
                             const std::filesystem::path& caseDir, int dimension, double spacing, double margin,
                             std::vector<std::string>& notes) {
    for (auto& r : settings.regions) {
        if (r.kind != "surface") continue;
        EntryContext where{dictFile.string(), r.line, "regions." + r.name + "." + r.surfaceKey};
        const double reach = r.distance + margin;
        auto nodesFor = [&](double lo0, double hi0, double lo1, double hi1, double lo2, double hi2) {
            const double pad = 2 * (reach + 2 * spacing);
            double n = (std::ceil((hi0 - lo0 + pad) / spacing) + 2) * (std::ceil((hi1 - lo1 + pad) / spacing) + 2);
            if (dimension == 3) n *= std::ceil((hi2 - lo2 + pad) / spacing) + 2;
            if (n > kMaxNodes) {
                std::ostringstream o;
                o << "a region whose signed-distance grid (cells of " << spacing << " m over its bounding box grown by "
                  << reach << " m) fits in " << kMaxNodes << " nodes; this one needs " << n
                  << " (give a large region as a box)";
                throw InputError(where.dictFile, where.line, where.key, o.str());
            }
        };
        if (dimension == 3) {
            if (r.surfaceKey == "polygon")
                throw InputError(where.dictFile, where.line, where.key,
                                 "a 2-D polygon region in a 2-D case; this case is 3-D (give stl, obj or off)");
            const std::filesystem::path file =
                std::filesystem::path(r.surfaceFile).is_absolute() ? std::filesystem::path(r.surfaceFile) : caseDir / r.surfaceFile;
            TriangleSurface surface = readSurfaceFile(file, where, notes);
            // scale, rotate, translate (refinementDict, as preProcessDict's shapes): the grid
            // is sampled around where the surface is at t = 0; a motion shifts the lookup
            // (RefinementRegions::targetLevel), so it moves the surface from there. scale > 0
            // and a rotation keep the outward orientation and the closed, simple surface.
            transformSurface(r.transform, surface);
            double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
            for (const auto& p : surface.points)
                for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
            nodesFor(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
            auto solid = makeMeshSolid(surface);
            r.mask = std::make_shared<RegionMask>(regionMaskOfSolid<3>(*solid, spacing, reach));
        } else {
            if (r.surfaceKey != "polygon")
                throw InputError(where.dictFile, where.line, where.key,
                                 "a closed-surface region from constant/triSurface is 3-D; in a 2-D case give "
                                 "polygon: [[x, y], ...] (or a box)");
            std::vector<Vector3> points = r.polygon;   // placed as a surface is, above
            for (auto& p : points) p = transformPoint(r.transform, p);
            const Polyline2D loop = simplePolygon(points, where);
            double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
            for (const auto& p : loop.points)
                for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
            nodesFor(lo[0], hi[0], lo[1], hi[1], 0, 0);
            auto solid = makeLoopSolid({loop});
            r.mask = std::make_shared<RegionMask>(regionMaskOfSolid<2>(*solid, spacing, reach));
        }
        std::ostringstream o;
        o << "refinement region " << r.name << ": signed-distance grid " << r.mask->count[0] << " x "
          << r.mask->count[1];
        if (dimension == 3) o << " x " << r.mask->count[2];
        o << " nodes, cell " << spacing << " m";
        notes.push_back(o.str());
    }
}

} // namespace sph::geometry
