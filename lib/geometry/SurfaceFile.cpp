// CGAL translation unit 1 of 2 (the other is MeshSolid.cpp): reading, checking, orienting and
// slicing surface files. Each CGAL unit costs about a minute to compile here, so everything
// that needs the Surface_mesh and PMP headers but not the AABB tree lives in this one file.

#include "geometry/SurfaceFile.h"

#include "core/InputError.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Polygon_mesh_slicer.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <sstream>
#include <system_error>

namespace sph::geometry {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

[[noreturn]] void fail(const EntryContext& w, const std::string& what) {
    throw InputError(w.dictFile, w.line, w.key, what);
}

Mesh toMesh(const TriangleSurface& s) {
    Mesh m;
    std::vector<Mesh::Vertex_index> v;
    v.reserve(s.points.size());
    for (const auto& p : s.points) v.push_back(m.add_vertex(K::Point_3(p[0], p[1], p[2])));
    for (const auto& t : s.triangles) m.add_face(v[t[0]], v[t[1]], v[t[2]]);
    return m;
}

double signedArea(const Polyline2D& p) {
    double a = 0;
    const std::size_t n = p.points.size();
    for (std::size_t i = 0; i < n; ++i) {
        const auto& u = p.points[i];
        const auto& w = p.points[(i + 1) % n];
        a += u[0] * w[1] - w[0] * u[1];
    }
    return a / 2;
}

bool pointInLoop(const std::array<double, 2>& q, const Polyline2D& p) {
    bool in = false;
    const std::size_t n = p.points.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const auto& a = p.points[i];
        const auto& b = p.points[j];
        if ((a[1] > q[1]) != (b[1] > q[1]) &&
            q[0] < (b[0] - a[0]) * (q[1] - a[1]) / (b[1] - a[1]) + a[0])
            in = !in;
    }
    return in;
}

} // namespace

TriangleSurface readSurfaceFile(const std::filesystem::path& file, const EntryContext& where,
                                std::vector<std::string>& notes) {
    const std::string f = file.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        fail(where, "an existing surface file, '" + f + "' not found");
    Mesh m;
    // PMP's reader reads a polygon soup, merges duplicate points (STL stores each triangle's
    // corners separately), orients the soup consistently and builds the mesh.
    bool ok = false;
    try {
        ok = PMP::IO::read_polygon_mesh(f, m);
    } catch (const std::exception& e) {
        fail(where, "a readable surface file, '" + f + "': " + e.what());
    }
    if (!ok || m.number_of_faces() == 0)
        fail(where, "a readable, non-empty surface file, '" + f +
                        "' could not be read as a surface (corrupt, empty, or its polygons "
                        "cannot be joined into a manifold surface)");
    if (!CGAL::is_triangle_mesh(m)) PMP::triangulate_faces(m);

    std::size_t degenerate = 0;
    for (auto fc : m.faces())
        if (PMP::is_degenerate_triangle_face(fc, m)) ++degenerate;
    if (degenerate > 0)
        fail(where, "a surface without degenerate triangles, '" + f + "' has " +
                        std::to_string(degenerate) +
                        " zero-area triangles (repeated or collinear corners): repair it (e.g. "
                        "in MeshLab or Blender)");
    std::size_t border = 0;
    for (auto h : m.halfedges())
        if (m.is_border(h)) ++border;
    if (border > 0)
        fail(where, "a closed surface (one bounding a volume), '" + f + "' has " +
                        std::to_string(border) + " border edges (holes or open faces)");
    if (PMP::does_self_intersect(m))
        fail(where, "a surface that does not intersect itself, '" + f +
                        "' self-intersects (overlapping or crossing triangles)");
    // Every component oriented so that the whole bounds a volume (nested shells: the outer
    // outward, a cavity inward), which is what the inside test and the normals assume. The
    // signed volume changes exactly when some component was turned round.
    const double before = PMP::volume(m);
    PMP::orient_to_bound_a_volume(m);
    const double after = PMP::volume(m);
    if (std::abs(after - before) > 1e-9 * std::abs(after))
        notes.push_back("'" + f + "' was not oriented to bound a volume (outward normals); " +
                        (std::abs(after + before) <= 1e-9 * std::abs(after)
                             ? std::string("all its triangles were reversed")
                             : std::string("some of its components were reversed")));

    TriangleSurface s;
    s.name = f;
    std::vector<std::uint32_t> index(m.number_of_vertices() + m.number_of_removed_vertices(), 0);
    for (auto v : m.vertices()) {
        index[v.idx()] = std::uint32_t(s.points.size());
        const auto& p = m.point(v);
        s.points.push_back({p.x(), p.y(), p.z()});
    }
    for (auto fc : m.faces()) {
        std::array<std::uint32_t, 3> t{};
        int k = 0;
        for (auto v : CGAL::vertices_around_face(m.halfedge(fc), m)) t[k++] = index[v.idx()];
        s.triangles.push_back(t);
    }
    return s;
}

Vector3 transformPoint(const ShapeSpec& s, const Vector3& p) {
    Vector3 x{p[0] * s.scale, p[1] * s.scale, p[2] * s.scale};
    if (s.rotateAngle != 0) {
        // Rodrigues: x cos + (k x x) sin + k (k . x)(1 - cos), k the unit axis.
        const double n = std::sqrt(s.rotateAxis[0] * s.rotateAxis[0] + s.rotateAxis[1] * s.rotateAxis[1] +
                                   s.rotateAxis[2] * s.rotateAxis[2]);
        const double k[3] = {s.rotateAxis[0] / n, s.rotateAxis[1] / n, s.rotateAxis[2] / n};
        const double a = s.rotateAngle * M_PI / 180, c = std::cos(a), sn = std::sin(a);
        const double kx[3] = {k[1] * x[2] - k[2] * x[1], k[2] * x[0] - k[0] * x[2], k[0] * x[1] - k[1] * x[0]};
        const double kd = k[0] * x[0] + k[1] * x[1] + k[2] * x[2];
        Vector3 r;
        for (int i = 0; i < 3; ++i) r[i] = x[i] * c + kx[i] * sn + k[i] * kd * (1 - c);
        x = r;
    }
    for (int i = 0; i < 3; ++i) x[i] += s.translate[i];
    return x;
}

void transformSurface(const ShapeSpec& s, TriangleSurface& surface) {
    for (auto& p : surface.points) p = transformPoint(s, p);
}

std::vector<Polyline2D> sliceSurface(const TriangleSurface& surface, double zCut,
                                     const EntryContext& where) {
    const Mesh m = toMesh(surface);
    CGAL::Polygon_mesh_slicer<Mesh, K> slicer(m);
    std::vector<std::vector<K::Point_3>> cuts;
    slicer(K::Plane_3(0, 0, 1, -zCut), std::back_inserter(cuts));
    std::vector<Polyline2D> loops;
    for (const auto& c : cuts) {
        Polyline2D p;
        p.name = surface.name;
        p.closed = true;
        for (const auto& q : c) p.points.push_back({q.x(), q.y()});
        if (p.points.size() > 1 && p.points.front() == p.points.back()) p.points.pop_back();
        if (p.points.size() < 3 || std::abs(signedArea(p)) == 0) continue;   // touching only
        loops.push_back(std::move(p));
    }
    if (loops.empty()) {
        std::ostringstream z;
        z << zCut;
        fail(where, "a slice plane that cuts the surface: z = " + z.str() + " misses '" + surface.name +
                        "' (or only touches it)");
    }
    // A loop inside an even number of others bounds solid (counter-clockwise), inside an odd
    // number it bounds a hole (clockwise).
    for (std::size_t i = 0; i < loops.size(); ++i) {
        int depth = 0;
        for (std::size_t j = 0; j < loops.size(); ++j)
            if (j != i && pointInLoop(loops[i].points[0], loops[j])) ++depth;
        const bool ccw = signedArea(loops[i]) > 0;
        if (ccw != (depth % 2 == 0)) std::reverse(loops[i].points.begin(), loops[i].points.end());
    }
    return loops;
}

} // namespace sph::geometry
