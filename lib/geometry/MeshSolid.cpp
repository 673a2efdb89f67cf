// CGAL translation unit 2 of 2 (the other is SurfaceFile.cpp): AABB trees for signed
// distances to triangle surfaces (3-D) and segment chains (2-D, segments embedded at z = 0).

#include "geometry/MeshSolid.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <stdexcept>

namespace sph::geometry {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

// ----------------------------------------------------------------- 3-D: triangle surfaces
class MeshSolid final : public Solid<3> {
    using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

public:
    explicit MeshSolid(const TriangleSurface& s) {
        std::vector<Mesh::Vertex_index> v;
        for (const auto& p : s.points) v.push_back(mesh_.add_vertex(Point(p[0], p[1], p[2])));
        for (const auto& t : s.triangles)
            if (mesh_.add_face(v[t[0]], v[t[1]], v[t[2]]) == Mesh::null_face())
                throw std::invalid_argument("makeMeshSolid: '" + s.name + "' is not a manifold triangle surface");
        for (int k = 0; k < 3; ++k) b_.min[k] = 1e300, b_.max[k] = -1e300;
        for (const auto& p : s.points)
            for (int k = 0; k < 3; ++k) b_.min[k] = std::min(b_.min[k], p[k]), b_.max[k] = std::max(b_.max[k], p[k]);
        normals_.resize(mesh_.number_of_faces());
        for (auto f : mesh_.faces()) {
            auto h = mesh_.halfedge(f);
            const Point& a = mesh_.point(mesh_.source(h));
            const Point& b = mesh_.point(mesh_.target(h));
            const Point& c = mesh_.point(mesh_.target(mesh_.next(h)));
            K::Vector_3 n = CGAL::cross_product(b - a, c - a);
            n = n / std::sqrt(n.squared_length());
            normals_[f.idx()] = {{n.x(), n.y(), n.z()}};
        }
        tree_.insert(faces(mesh_).first, faces(mesh_).second, mesh_);
        tree_.accelerate_distance_queries();
        side_ = std::make_unique<CGAL::Side_of_triangle_mesh<Mesh, K>>(mesh_);
    }
    SurfacePoint<3> nearest(const Vec<3>& x) const override {
        const Point q(x[0], x[1], x[2]);
        const auto [c, f] = tree_.closest_point_and_primitive(q);
        SurfacePoint<3> s;
        s.normal = normals_[f.idx()];
        const Vec<3> cx{{c.x() - x[0], c.y() - x[1], c.z() - x[2]}};
        const Real d = norm(cx);
        s.signedDistance = inside(x) ? -d : d;
        s.planeDistance = std::abs(dot(cx, s.normal));
        return s;
    }
    bool inside(const Vec<3>& x) const override {
        return (*side_)(Point(x[0], x[1], x[2])) == CGAL::ON_BOUNDED_SIDE;
    }
    Bounds<3> bounds() const override { return b_; }

private:
    Mesh mesh_;
    Tree tree_;
    std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, K>> side_;
    std::vector<Vec<3>> normals_;
    Bounds<3> b_;
};

// ----------------------------------------------------------------- 2-D: segment chains
// Segments embedded at z = 0; the sign of the distance comes from the pseudo-normal of the
// nearest feature (the segment's normal, or at a shared vertex the sum of its two segments'
// unit normals), which is exact for consistently oriented polygons.
class SegmentSolid final : public Solid<2> {
    using Segment = K::Segment_3;
    using Iterator = std::vector<Segment>::const_iterator;
    using Primitive = CGAL::AABB_segment_primitive<K, Iterator>;
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

public:
    explicit SegmentSolid(const std::vector<Polyline2D>& chains) {
        for (int k = 0; k < 2; ++k) b_.min[k] = 1e300, b_.max[k] = -1e300;
        for (const Polyline2D& p : chains) {
            const std::size_t n = p.points.size();
            const std::size_t m = p.closed ? n : n - 1;
            const std::size_t first = segs_.size();
            for (std::size_t i = 0; i < m; ++i) {
                const auto& a = p.points[i];
                const auto& b = p.points[(i + 1) % n];
                const double l = std::hypot(b[0] - a[0], b[1] - a[1]);
                if (l == 0) continue;
                segs_.emplace_back(Point(a[0], a[1], 0), Point(b[0], b[1], 0));
                normal_.push_back({{(b[1] - a[1]) / l, -(b[0] - a[0]) / l}});
                for (const auto& q : {a, b})
                    for (int k = 0; k < 2; ++k) b_.min[k] = std::min(b_.min[k], q[k]), b_.max[k] = std::max(b_.max[k], q[k]);
            }
            const std::size_t count = segs_.size() - first;
            for (std::size_t i = 0; i < count; ++i) {
                const bool hasPrev = p.closed || i > 0, hasNext = p.closed || i + 1 < count;
                prev_.push_back(hasPrev ? first + (i + count - 1) % count : npos);
                next_.push_back(hasNext ? first + (i + 1) % count : npos);
            }
        }
        if (segs_.empty()) throw std::invalid_argument("SegmentSolid: no segment of non-zero length");
        tree_.insert(segs_.begin(), segs_.end());
        tree_.accelerate_distance_queries();
    }
    SurfacePoint<2> nearest(const Vec<2>& x) const override {
        const Point q(x[0], x[1], 0);
        const auto [c, it] = tree_.closest_point_and_primitive(q);
        const std::size_t i = std::size_t(it - segs_.begin());
        const Segment& s = segs_[i];
        const Vec<2> cx{{x[0] - c.x(), x[1] - c.y()}};
        const Real d = norm(cx);
        // Which feature: the start vertex, the end vertex or the segment's interior.
        const double len2 = s.squared_length();
        const double t = ((c.x() - s.source().x()) * (s.target().x() - s.source().x()) +
                          (c.y() - s.source().y()) * (s.target().y() - s.source().y())) / len2;
        Vec<2> pseudo = normal_[i];
        const double eps = 1e-12;
        if (t <= eps && prev_[i] != npos) pseudo = normal_[i] + normal_[prev_[i]];
        else if (t >= 1 - eps && next_[i] != npos) pseudo = normal_[i] + normal_[next_[i]];
        SurfacePoint<2> r;
        r.normal = normal_[i];
        r.signedDistance = dot(cx, pseudo) < 0 ? -d : d;
        r.planeDistance = std::abs(dot(cx, normal_[i]));
        return r;
    }
    Bounds<2> bounds() const override { return b_; }

private:
    static constexpr std::size_t npos = std::size_t(-1);
    std::vector<Segment> segs_;
    std::vector<Vec<2>> normal_;
    std::vector<std::size_t> prev_, next_;
    Tree tree_;
    Bounds<2> b_;
};

} // namespace

std::shared_ptr<const Solid<3>> makeMeshSolid(const TriangleSurface& surface) {
    return std::make_shared<MeshSolid>(surface);
}

std::shared_ptr<const Solid<2>> makeLoopSolid(const std::vector<Polyline2D>& loops) {
    for (const auto& l : loops)
        if (!l.closed) throw std::invalid_argument("makeLoopSolid: '" + l.name + "' is not closed");
    return std::make_shared<SegmentSolid>(loops);
}

std::shared_ptr<const Solid<2>> makeLineSolid(const Polyline2D& line) {
    Polyline2D open = line;
    open.closed = false;
    return std::make_shared<SegmentSolid>(std::vector<Polyline2D>{open});
}

} // namespace sph::geometry
