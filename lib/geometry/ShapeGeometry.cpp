#include "geometry/ShapeGeometry.h"

#include "core/InputError.h"
#include "geometry/MeshSolid.h"
#include "geometry/Tessellation.h"

#include <algorithm>
#include <cmath>

namespace sph::geometry {

namespace {

[[noreturn]] void fail(const EntryContext& w, const std::string& what) {
    throw InputError(w.dictFile, w.line, w.key, what);
}

bool properlyCross(const P2& a, const P2& b, const P2& c, const P2& d) {
    auto orient = [](const P2& p, const P2& q, const P2& r) {
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    };
    const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

// A user polygon / polyline: no two non-adjacent edges cross (O(n^2): typed point lists are short).
void checkSimple(const Polyline2D& p, const EntryContext& where) {
    const std::size_t n = p.points.size();
    const std::size_t m = p.closed ? n : n - 1;
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = i + 2; j < m; ++j) {
            if (p.closed && i == 0 && j == m - 1) continue;   // adjacent through the closing edge
            if (properlyCross(p.points[i], p.points[(i + 1) % n], p.points[j], p.points[(j + 1) % n]))
                fail(where, "a " + std::string(p.closed ? "polygon" : "polyline") +
                                " that does not cross itself: edges " + std::to_string(i + 1) + " and " +
                                std::to_string(j + 1) + " cross");
        }
}

template <int D>
Vec<D> vec(const Vector3& a) {
    Vec<D> v;
    for (int k = 0; k < D; ++k) v[k] = a[k];
    return v;
}

P3 p3(const Vector3& a) { return {a[0], a[1], a[2]}; }

} // namespace

template <int D>
ShapeGeometry<D> buildShape(const ShapeSpec& s, Real dp, const std::filesystem::path& caseDir,
                            const EntryContext& where, bool withSolid) {
    ShapeGeometry<D> g;
    const Real tol = 1e-6 * dp;
    const std::string& k = s.kind;
    if (k == "box" || k == "solidBox") {
        if constexpr (D == 3) {
            g.surfaces.push_back(tessellateBox(p3(s.box.min), p3(s.box.max), dp, false, 0, where.key));
        } else {
            g.lines = tessellateRectangle({s.box.min[0], s.box.min[1]}, {s.box.max[0], s.box.max[1]}, dp,
                                          false, 0, where.key);
        }
        if (withSolid) g.solid = std::make_shared<BoxSolid<D>>(vec<D>(s.box.min), vec<D>(s.box.max), tol);
    } else if (k == "sphere" || k == "circle") {
        const Vector3 c = transformPoint(s, s.centre);
        const Real r = s.radius * s.scale;
        if constexpr (D == 3) g.surfaces.push_back(tessellateSphere(p3(c), r, dp, where.key));
        else g.lines.push_back(tessellateCircle({c[0], c[1]}, r, dp, where.key));
        if (withSolid) g.solid = std::make_shared<BallSolid<D>>(vec<D>(c), r);
    } else if (k == "cylinder") {
        if constexpr (D == 3) {
            const Vector3 a = transformPoint(s, s.point1), b = transformPoint(s, s.point2);
            const Real r = s.radius * s.scale;
            g.surfaces.push_back(tessellateCylinder(p3(a), p3(b), r, dp, where.key));
            if (withSolid) g.solid = std::make_shared<CylinderSolid>(vec<3>(a), vec<3>(b), r);
        }
    } else if (k == "polygon" || k == "polyline") {
        if constexpr (D == 2) {
            Polyline2D p;
            p.name = where.key;
            p.closed = k == "polygon";
            for (const Vector3& q : s.points) {
                const Vector3 t = transformPoint(s, q);
                p.points.push_back({t[0], t[1]});
            }
            checkSimple(p, where);
            if (p.closed) {
                const double a = signedArea(p);
                if (std::abs(a) < dp * dp * 1e-9) fail(where, "a polygon enclosing an area (its points are collinear)");
                if (a < 0) {
                    std::reverse(p.points.begin(), p.points.end());
                    g.notes.push_back(where.key + ": the polygon was clockwise; taken counter-clockwise");
                }
            }
            g.lines.push_back(subdivide(p, dp));
            g.openLine = !p.closed;
            if (withSolid) g.solid = p.closed ? makeLoopSolid({p}) : makeLineSolid(p);
        }
    } else if (k == "stl" || k == "obj" || k == "off") {
        const std::filesystem::path file = std::filesystem::path(s.file).is_absolute() ? std::filesystem::path(s.file) : caseDir / s.file;
        TriangleSurface surf = readSurfaceFile(file, where, g.notes);
        if constexpr (D == 3) {
            transformSurface(s, surf);
            if (withSolid) g.solid = makeMeshSolid(surf);
            g.surfaces.push_back(std::move(surf));
        } else {
            // 2-D: cut the file as it is at z = sliceZ, then transform the cut in the plane.
            std::vector<Polyline2D> loops = sliceSurface(surf, s.sliceZ, where);
            for (Polyline2D& l : loops)
                for (auto& q : l.points) {
                    const Vector3 t = transformPoint(s, {q[0], q[1], 0});
                    q = {t[0], t[1]};
                }
            if (withSolid) g.solid = makeLoopSolid(loops);
            g.lines = std::move(loops);
        }
    } else {
        throw std::logic_error("buildShape: geometry '" + k + "' is not a shape");
    }
    if (withSolid && !g.solid) throw std::logic_error("buildShape: '" + k + "' in " + std::to_string(D) + "-D");
    return g;
}

template ShapeGeometry<2> buildShape<2>(const ShapeSpec&, Real, const std::filesystem::path&, const EntryContext&, bool);
template ShapeGeometry<3> buildShape<3>(const ShapeSpec&, Real, const std::filesystem::path&, const EntryContext&, bool);

} // namespace sph::geometry
