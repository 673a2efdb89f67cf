#include "geometry/Tessellation.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace sph::geometry {

namespace {

int pieces(double length, Real dp) { return std::max(1, int(std::ceil(length / dp - 1e-9))); }

// One planar grid of nu x nv quads spanning o + [0,1]u + [0,1]v, normal along u x v.
void grid(TriangleSurface& s, const P3& o, const P3& u, const P3& v, int nu, int nv) {
    const std::uint32_t base = std::uint32_t(s.points.size());
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i) {
            P3 p;
            for (int k = 0; k < 3; ++k) p[k] = o[k] + u[k] * double(i) / nu + v[k] * double(j) / nv;
            s.points.push_back(p);
        }
    auto at = [&](int i, int j) { return base + std::uint32_t(j * (nu + 1) + i); };
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            s.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            s.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
}

P3 sub(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
P3 cross(const P3& a, const P3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot3(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
P3 unit(const P3& a) {
    const double l = std::sqrt(dot3(a, a));
    return {a[0] / l, a[1] / l, a[2] / l};
}

} // namespace

TriangleSurface tessellateBox(const P3& min, const P3& max, Real dp, bool inward, unsigned openFaces,
                              const std::string& name) {
    TriangleSurface s;
    s.name = name;
    for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;   // e_a x e_b = e_k
        for (int side = 0; side < 2; ++side) {
            if (openFaces & (1u << (2 * k + side))) continue;
            P3 o = min;
            o[k] = side ? max[k] : min[k];
            P3 u{0, 0, 0}, v{0, 0, 0};
            u[a] = max[a] - min[a];
            v[b] = max[b] - min[b];
            // Outward of a solid: -e_k on the min face, +e_k on the max face; tanks the reverse.
            const bool plus = (side == 1) != inward;
            if (plus) grid(s, o, u, v, pieces(u[a], dp), pieces(v[b], dp));
            else grid(s, o, v, u, pieces(v[b], dp), pieces(u[a], dp));
        }
    }
    // Faces meet on shared points (computed the same way on both faces, so equal exactly):
    // one connected surface, closed when no face is open.
    std::map<P3, std::uint32_t> unique;
    std::vector<std::uint32_t> to(s.points.size());
    std::vector<P3> pts;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        auto [it, inserted] = unique.emplace(s.points[i], std::uint32_t(pts.size()));
        if (inserted) pts.push_back(s.points[i]);
        to[i] = it->second;
    }
    for (auto& t : s.triangles)
        for (auto& v : t) v = to[v];
    s.points = std::move(pts);
    return s;
}

TriangleSurface tessellateSphere(const P3& c, Real r, Real dp, const std::string& name) {
    TriangleSurface s;
    s.name = name;
    const int nt = std::max(4, pieces(M_PI * r, dp));
    const int np = std::max(8, pieces(2 * M_PI * r, dp));
    s.points.push_back({c[0], c[1], c[2] + r});   // north pole 0
    for (int i = 1; i < nt; ++i) {
        const double th = M_PI * i / nt;
        for (int j = 0; j < np; ++j) {
            const double ph = 2 * M_PI * j / np;
            s.points.push_back({c[0] + r * std::sin(th) * std::cos(ph), c[1] + r * std::sin(th) * std::sin(ph),
                                c[2] + r * std::cos(th)});
        }
    }
    const std::uint32_t south = std::uint32_t(s.points.size());
    s.points.push_back({c[0], c[1], c[2] - r});
    auto ring = [&](int i, int j) { return std::uint32_t(1 + (i - 1) * np + (j % np)); };
    for (int j = 0; j < np; ++j) s.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i < nt - 1; ++i)
        for (int j = 0; j < np; ++j) {
            s.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
            s.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
        }
    for (int j = 0; j < np; ++j) s.triangles.push_back({south, ring(nt - 1, j + 1), ring(nt - 1, j)});
    return s;
}

TriangleSurface tessellateCylinder(const P3& p1, const P3& p2, Real r, Real dp, const std::string& name) {
    TriangleSurface s;
    s.name = name;
    const P3 axisv = sub(p2, p1);
    const double len = std::sqrt(dot3(axisv, axisv));
    const P3 w = unit(axisv);
    P3 e{0, 0, 0};
    e[std::abs(w[0]) < 0.9 ? 0 : 1] = 1;
    const P3 u = unit(cross(w, e)), v = cross(w, u);   // u x v = w
    const int na = std::max(8, pieces(2 * M_PI * r, dp)), nl = pieces(len, dp), nr = pieces(r, dp);
    auto at = [&](double t, double rho, double ph) {
        P3 p;
        for (int k = 0; k < 3; ++k)
            p[k] = p1[k] + w[k] * t + rho * (u[k] * std::cos(ph) + v[k] * std::sin(ph));
        return p;
    };
    // Mantle: rings along the axis; (angle, t) runs so that the normal points outwards.
    const std::uint32_t m0 = 0;
    for (int l = 0; l <= nl; ++l)
        for (int j = 0; j < na; ++j) s.points.push_back(at(len * l / nl, r, 2 * M_PI * j / na));
    auto mi = [&](int l, int j) { return m0 + std::uint32_t(l * na + (j % na)); };
    for (int l = 0; l < nl; ++l)
        for (int j = 0; j < na; ++j) {
            s.triangles.push_back({mi(l, j), mi(l, j + 1), mi(l + 1, j + 1)});
            s.triangles.push_back({mi(l, j), mi(l + 1, j + 1), mi(l + 1, j)});
        }
    // Caps: concentric rings sharing the mantle's end rings, a centre point each.
    for (int cap = 0; cap < 2; ++cap) {
        const double t = cap ? len : 0;
        const std::uint32_t centre = std::uint32_t(s.points.size());
        s.points.push_back(at(t, 0, 0));
        const std::uint32_t first = std::uint32_t(s.points.size());
        for (int q = 1; q < nr; ++q)
            for (int j = 0; j < na; ++j) s.points.push_back(at(t, r * q / nr, 2 * M_PI * j / na));
        auto ci = [&](int q, int j) {   // ring q = 1..nr (nr = the mantle's end ring)
            if (q == nr) return mi(cap ? nl : 0, j);
            return first + std::uint32_t((q - 1) * na + (j % na));
        };
        for (int j = 0; j < na; ++j) {
            // Bottom cap normal -w: clockwise seen from +w; top cap +w: counter-clockwise.
            if (cap) s.triangles.push_back({centre, ci(1, j), ci(1, j + 1)});
            else s.triangles.push_back({centre, ci(1, j + 1), ci(1, j)});
            for (int q = 1; q < nr; ++q) {
                if (cap) {
                    s.triangles.push_back({ci(q, j), ci(q + 1, j), ci(q + 1, j + 1)});
                    s.triangles.push_back({ci(q, j), ci(q + 1, j + 1), ci(q, j + 1)});
                } else {
                    s.triangles.push_back({ci(q, j), ci(q + 1, j + 1), ci(q + 1, j)});
                    s.triangles.push_back({ci(q, j), ci(q, j + 1), ci(q + 1, j + 1)});
                }
            }
        }
    }
    return s;
}

std::vector<Polyline2D> tessellateRectangle(const P2& min, const P2& max, Real dp, bool inward,
                                            unsigned openFaces, const std::string& name) {
    // Corners counter-clockwise and the face bit of the edge leaving each corner.
    const P2 c[4] = {{min[0], min[1]}, {max[0], min[1]}, {max[0], max[1]}, {min[0], max[1]}};
    const unsigned face[4] = {1u << 2, 1u << 1, 1u << 3, 1u << 0};   // bottom, right, top, left
    std::vector<std::pair<P2, P2>> edges;
    std::vector<unsigned> faces;
    for (int e = 0; e < 4; ++e) {
        if (inward) edges.push_back({c[(4 - e) % 4], c[(3 - e + 4) % 4]}), faces.push_back(face[(3 - e + 4) % 4]);
        else edges.push_back({c[e], c[(e + 1) % 4]}), faces.push_back(face[e]);
    }
    std::vector<Polyline2D> out;
    bool anyOpen = false;
    for (unsigned f : faces) anyOpen = anyOpen || (openFaces & f);
    if (!anyOpen) {
        Polyline2D p;
        p.name = name;
        p.closed = true;
        for (const auto& e : edges) p.points.push_back(e.first);
        out.push_back(subdivide(p, dp));
        return out;
    }
    // Start after an open edge so each chain is contiguous.
    int start = 0;
    while (!(openFaces & faces[start])) ++start;
    Polyline2D cur;
    for (int n = 1; n <= 4; ++n) {
        const int e = (start + n) % 4;
        if (openFaces & faces[e]) {
            if (!cur.points.empty()) out.push_back(subdivide(cur, dp));
            cur = Polyline2D{};
            continue;
        }
        if (cur.points.empty()) {
            cur.name = name;
            cur.closed = false;
            cur.points.push_back(edges[e].first);
        }
        cur.points.push_back(edges[e].second);
    }
    if (!cur.points.empty()) out.push_back(subdivide(cur, dp));
    return out;
}

Polyline2D tessellateCircle(const P2& c, Real r, Real dp, const std::string& name) {
    Polyline2D p;
    p.name = name;
    p.closed = true;
    const int n = std::max(8, pieces(2 * M_PI * r, dp));
    for (int i = 0; i < n; ++i)
        p.points.push_back({c[0] + r * std::cos(2 * M_PI * i / n), c[1] + r * std::sin(2 * M_PI * i / n)});
    return p;
}

Polyline2D subdivide(const Polyline2D& p, Real dp) {
    Polyline2D out;
    out.name = p.name;
    out.closed = p.closed;
    const std::size_t n = p.points.size();
    const std::size_t m = p.closed ? n : n - 1;
    for (std::size_t i = 0; i < m; ++i) {
        const P2& a = p.points[i];
        const P2& b = p.points[(i + 1) % n];
        const int k = pieces(std::hypot(b[0] - a[0], b[1] - a[1]), dp);
        for (int j = 0; j < k; ++j)
            out.points.push_back({a[0] + (b[0] - a[0]) * j / k, a[1] + (b[1] - a[1]) * j / k});
    }
    if (!p.closed) out.points.push_back(p.points.back());
    return out;
}

double signedArea(const Polyline2D& p) {
    double a = 0;
    const std::size_t n = p.points.size();
    for (std::size_t i = 0; i < n; ++i) {
        const P2& u = p.points[i];
        const P2& w = p.points[(i + 1) % n];
        a += u[0] * w[1] - w[0] * u[1];
    }
    return a / 2;
}

double enclosedVolume(const TriangleSurface& s) {
    double v = 0;
    for (const auto& t : s.triangles)
        v += dot3(s.points[t[0]], cross(s.points[t[1]], s.points[t[2]]));
    return v / 6;
}

} // namespace sph::geometry
