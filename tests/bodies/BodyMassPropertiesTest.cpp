// Rigid-body mass properties (bodies/BodyMassProperties.h) against exact values: boxes
// (exact for any polyhedron formula: the box is its own tessellation), a tessellated sphere
// (bracketed by the inscribed and circumscribed balls, which is rigorous because the chord
// polyhedron lies between them), 2-D rectangles and regular polygons (closed forms).
#include "bodies/BodyMassProperties.h"

#include "bodies/TestIcosphere.h"
#include "core/InputError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace sph;

namespace {

// A box [lo, hi] as 12 outward triangles, optionally rotated by R and shifted.
geometry::TriangleSurface boxSurface(std::array<double, 3> lo, std::array<double, 3> hi,
                                     const double Rm[3][3] = nullptr,
                                     std::array<double, 3> shift = {0, 0, 0}) {
    geometry::TriangleSurface s;
    for (int i = 0; i < 8; ++i) {
        std::array<double, 3> p{(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]};
        if (Rm) {
            std::array<double, 3> q{};
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) q[a] += Rm[a][b] * p[b];
            p = q;
        }
        for (int k = 0; k < 3; ++k) p[k] += shift[k];
        s.points.push_back(p);
    }
    // Faces as quads (corner bits), each counter-clockwise seen from outside.
    const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : q) {
        s.triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[1]), std::uint32_t(f[2])});
        s.triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[2]), std::uint32_t(f[3])});
    }
    return s;
}

} // namespace

// A box a x b x c: V = abc, centre the middle, Ixx = m (b^2 + c^2)/12, no products of
// inertia. The formula is exact for polyhedra: only round-off remains (1e-12 relative).
TEST(BodyMassProperties, BoxExact) {
    const double a = 0.161, b = 0.403, c = 0.161, rho = 1200;   // the SPHERIC 2 obstacle
    const auto s = boxSurface({0.6635, 0.2955, 0}, {0.6635 + a, 0.2955 + b, c});
    const BodyMassProperties p = bodyMassProperties3("obstacle", s.points, s.triangles, rho);
    const double m = rho * a * b * c;
    EXPECT_NEAR(p.volume, a * b * c, 1e-12 * a * b * c);
    EXPECT_NEAR(p.mass, m, 1e-12 * m);
    EXPECT_NEAR(p.centre[0], 0.6635 + a / 2, 1e-12);
    EXPECT_NEAR(p.centre[1], 0.2955 + b / 2, 1e-12);
    EXPECT_NEAR(p.centre[2], c / 2, 1e-12);
    const double I[3] = {m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(p.inertia[i][j], i == j ? I[i] : 0.0, 1e-12 * I[0]) << i << j;
}

// Rotated and shifted: the tensor turns as R I R^T and the centre as R c + shift.
TEST(BodyMassProperties, RotatedBoxTensorTransforms) {
    const double th = 0.7, ph = -0.4;
    const double Rz[3][3] = {{std::cos(th), -std::sin(th), 0}, {std::sin(th), std::cos(th), 0}, {0, 0, 1}};
    const double Rx[3][3] = {{1, 0, 0}, {0, std::cos(ph), -std::sin(ph)}, {0, std::sin(ph), std::cos(ph)}};
    double Rm[3][3] = {};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) Rm[i][j] += Rz[i][k] * Rx[k][j];
    const double a = 2, b = 1, c = 0.5, rho = 3;
    const std::array<double, 3> shift{10, -5, 3};
    const auto s = boxSurface({-a / 2, -b / 2, -c / 2}, {a / 2, b / 2, c / 2}, Rm, shift);
    const BodyMassProperties p = bodyMassProperties3("box", s.points, s.triangles, rho);
    const double m = rho * a * b * c;
    const double I0[3] = {m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12};
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p.centre[k], shift[k], 1e-12);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double e = 0;
            for (int k = 0; k < 3; ++k) e += Rm[i][k] * I0[k] * Rm[j][k];
            EXPECT_NEAR(p.inertia[i][j], e, 1e-12 * I0[0]) << i << j;
        }
}

// Icosphere of radius R, 20 * 16^2 = 5120 triangles, centred off the origin. The chord
// polyhedron lies between the balls of radius r_in and R, so V and each principal moment
// (8/15 pi rho r^5 for a ball) are bracketed by the two balls' values; the bracket is
// 5 (R - r_in)/R ~ 0.3 % wide here. The mesh has icosahedral symmetry, so the tensor is
// isotropic (products of inertia 0) to round-off; the centre is the sphere's centre.
TEST(BodyMassProperties, TessellatedSphereBracketedByBalls) {
    const double R = 0.5, rho = 1000;
    const std::array<double, 3> c{1, 2, -0.5};
    const auto s = test::icosphere(R, 16, c);
    const BodyMassProperties p = bodyMassProperties3("ball", s.points, s.triangles, rho);
    const double rIn = test::inRadius(s, c);
    ASSERT_LT(rIn, R);
    ASSERT_GT(rIn, 0.998 * R);
    const double pi = std::numbers::pi;
    EXPECT_GT(p.volume, 4.0 / 3 * pi * std::pow(rIn, 3));
    EXPECT_LT(p.volume, 4.0 / 3 * pi * std::pow(R, 3));
    const double Iin = 8.0 / 15 * pi * rho * std::pow(rIn, 5), Iout = 8.0 / 15 * pi * rho * std::pow(R, 5);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(p.centre[k], c[k], 1e-12);
        EXPECT_GT(p.inertia[k][k], Iin);
        EXPECT_LT(p.inertia[k][k], Iout);
        EXPECT_NEAR(p.inertia[k][k], p.inertia[0][0], 1e-12 * Iout);
        for (int j = 0; j < 3; ++j) {
            if (j != k) {
                EXPECT_NEAR(p.inertia[k][j], 0, 1e-12 * Iout);
            }
        }
    }
    // Independent check of the volume: sum of pyramids (face area x plane distance / 3).
    double V = 0;
    for (const auto& t : s.triangles) {
        const auto n = test::crossp(test::sub(s.points[t[1]], s.points[t[0]]),
                                    test::sub(s.points[t[2]], s.points[t[0]]));
        V += test::dotp(test::sub(s.points[t[0]], c), n) / 6;
    }
    EXPECT_NEAR(p.volume, V, 1e-12 * V);
}

TEST(BodyMassProperties, InwardOrOpenSurfaceIsAnError) {
    auto s = test::icosphere(1, 2);
    for (auto& t : s.triangles) std::swap(t[1], t[2]);   // inward
    EXPECT_THROW(bodyMassProperties3("inward", s.points, s.triangles, 1000), RunError);
    EXPECT_THROW(bodyMassProperties3("empty", {}, {}, 1000), RunError);
    const auto ok = test::icosphere(1, 2);
    EXPECT_THROW(bodyMassProperties3("zeroDensity", ok.points, ok.triangles, 0), RunError);
    try {
        bodyMassProperties3("inward", s.points, s.triangles, 1000);
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find("'inward'"), std::string::npos) << e.what();
    }
}

// 2-D rectangle a x b (per unit depth): A = ab, Ixx = m b^2/12, Iyy = m a^2/12,
// Izz = m (a^2 + b^2)/12.
TEST(BodyMassProperties, RectangleExact2D) {
    const double a = 0.4, b = 0.25, rho = 500, x0 = 3, y0 = -1;
    const std::vector<std::array<double, 2>> pts = {{x0, y0}, {x0 + a, y0}, {x0 + a, y0 + b}, {x0, y0 + b}};
    const BodyMassProperties p = bodyMassProperties2("plate", pts, rho);
    const double m = rho * a * b;
    EXPECT_NEAR(p.volume, a * b, 1e-14);
    EXPECT_NEAR(p.mass, m, 1e-12 * m);
    EXPECT_NEAR(p.centre[0], x0 + a / 2, 1e-13);
    EXPECT_NEAR(p.centre[1], y0 + b / 2, 1e-13);
    EXPECT_NEAR(p.inertia[0][0], m * b * b / 12, 1e-12 * m);
    EXPECT_NEAR(p.inertia[1][1], m * a * a / 12, 1e-12 * m);
    EXPECT_NEAR(p.inertia[2][2], m * (a * a + b * b) / 12, 1e-12 * m);
    EXPECT_NEAR(p.inertia[0][1], 0, 1e-12 * m);
    // Clockwise is an error.
    const std::vector<std::array<double, 2>> cw(pts.rbegin(), pts.rend());
    EXPECT_THROW(bodyMassProperties2("cw", cw, rho), RunError);
}

// Regular N-gon of circumradius R: A = N R^2 sin(a)/2 and Izz = rho N R^4 sin(a)(2 + cos(a))/12,
// a = 2 pi/N (sum of the N triangles (centre, v_k, v_k+1)); as N grows both approach the
// circle's pi R^2 and rho pi R^4/2 with relative error ~ (2 pi/N)^2/6 and ~ (2 pi/N)^2/3.
TEST(BodyMassProperties, CirclePolygon2D) {
    const double R = 0.5, rho = 1200, cx = 1, cy = 2;
    const double pi = std::numbers::pi;
    for (int N : {16, 256, 4096}) {
        std::vector<std::array<double, 2>> pts;
        for (int k = 0; k < N; ++k)
            pts.push_back({cx + R * std::cos(2 * pi * k / N), cy + R * std::sin(2 * pi * k / N)});
        const BodyMassProperties p = bodyMassProperties2("cylinder", pts, rho);
        const double a = 2 * pi / N;
        const double A = N * R * R * std::sin(a) / 2, Izz = rho * N * std::pow(R, 4) * std::sin(a) * (2 + std::cos(a)) / 12;
        EXPECT_NEAR(p.volume, A, 1e-12 * A);
        EXPECT_NEAR(p.inertia[2][2], Izz, 1e-11 * Izz);
        EXPECT_NEAR(p.inertia[0][0], Izz / 2, 1e-11 * Izz);   // symmetric: Ixx = Iyy = Izz/2
        EXPECT_NEAR(p.centre[0], cx, 1e-12);
        EXPECT_NEAR(p.centre[1], cy, 1e-12);
        EXPECT_NEAR(p.volume / (pi * R * R), 1, a * a / 6 * 1.01);
        EXPECT_NEAR(p.inertia[2][2] / (rho * pi * std::pow(R, 4) / 2), 1, a * a / 3 * 1.01);
    }
}

// Two halves of a box, computed apart and combined, give the whole box (parallel axis).
TEST(BodyMassProperties, CombinedPartsEqualTheWhole) {
    const double rho = 800;
    const std::vector<std::array<double, 2>> left = {{0, 0}, {1, 0}, {1, 0.5}, {0, 0.5}};
    const std::vector<std::array<double, 2>> right = {{1, 0}, {3, 0}, {3, 0.5}, {1, 0.5}};
    const std::vector<std::array<double, 2>> whole = {{0, 0}, {3, 0}, {3, 0.5}, {0, 0.5}};
    const BodyMassProperties c = combineBodyMassProperties(
        {bodyMassProperties2("l", left, rho), bodyMassProperties2("r", right, rho)});
    const BodyMassProperties w = bodyMassProperties2("w", whole, rho);
    EXPECT_NEAR(c.mass, w.mass, 1e-12 * w.mass);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.centre[k], w.centre[k], 1e-13);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(c.inertia[i][j], w.inertia[i][j], 1e-12 * w.inertia[2][2]);
    EXPECT_THROW(combineBodyMassProperties({}), RunError);
}
