// Boundary elements (geometry/BoundaryElements.h): areas add up to the surface area, normals
// point out of the solid into the fluid, every element is at most dp across.
#include "geometry/BoundaryElements.h"

#include "bodies/TestIcosphere.h"
#include "core/InputError.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace sph;

namespace {

template <int D>
double longestEdge(const BoundaryElementSet<D>& e, std::size_t s) {
    double L = 0;
    for (int i = 0; i < D; ++i)
        for (int j = i + 1; j < D; ++j) L = std::max(L, norm(e.vertices[s][i] - e.vertices[s][j]));
    return L;
}

template <int D>
double totalArea(const BoundaryElementSet<D>& e) {
    double A = 0;
    for (double a : e.area) A += a;
    return A;
}

template <int D>
void expectConsistent(const BoundaryElementSet<D>& e) {
    ASSERT_EQ(e.normal.size(), e.size());
    ASSERT_EQ(e.area.size(), e.size());
    ASSERT_EQ(e.patch.size(), e.size());
    ASSERT_EQ(e.vertices.size(), e.size());
    for (std::size_t s = 0; s < e.size(); ++s) {
        EXPECT_NEAR(norm(e.normal[s]), 1, 1e-14);
        Vec<D> c = Vec<D>::zero();
        for (int k = 0; k < D; ++k) c += e.vertices[s][k];
        EXPECT_NEAR(norm(c * (1.0 / D) - e.centre[s]), 0, 1e-14);
        ASSERT_GE(e.patch[s], 0);
        ASSERT_LT(std::size_t(e.patch[s]), e.patches.size());
    }
}

} // namespace

// 2-D tank 4 x 2 with an open top, dp = 0.03: the three closed sides, 8 m in all; each
// side in ceil(L/dp) equal segments; normals are the inward axis directions and point to
// the tank's centre.
TEST(BoundaryElements, BoxTank2D) {
    const double dp = 0.03;
    BoundaryElementSet<2> e;
    geometry::appendBoxTankElements<2>("tank", Vec2{{0, 0}}, Vec2{{4, 2}}, faceYMax, dp, e);
    expectConsistent(e);
    EXPECT_EQ(e.size(), std::size_t(134 + 2 * 67));   // ceil(4/0.03) + 2 ceil(2/0.03)
    EXPECT_NEAR(totalArea(e), 4 + 2 + 2, 1e-12);
    const Vec2 centre{{2, 1}};
    for (std::size_t s = 0; s < e.size(); ++s) {
        EXPECT_LE(e.area[s], dp * (1 + 1e-12));
        EXPECT_NEAR(longestEdge(e, s), e.area[s], 1e-15);
        EXPECT_GT(dot(centre - e.centre[s], e.normal[s]), 0);
        EXPECT_NEAR(std::fabs(e.normal[s][0]) + std::fabs(e.normal[s][1]), 1, 1e-15);   // axis
        EXPECT_LT(e.centre[s][1], 2);   // nothing on the open top
    }
}

// 3-D tank 3.22 x 1 x 1 (SPHERIC 2) with an open top: five faces, 3.22 + 2 (3.22 + 1) m^2;
// triangles at most dp across (legs <= dp/sqrt 2); normals into the tank.
TEST(BoundaryElements, BoxTank3D) {
    const double dp = 0.1;
    BoundaryElementSet<3> e;
    geometry::appendBoxTankElements<3>("tank", Vec3{{0, 0, 0}}, Vec3{{3.22, 1, 1}}, faceZMax, dp, e);
    expectConsistent(e);
    EXPECT_NEAR(totalArea(e), 3.22 + 2 * (3.22 + 1), 1e-11);
    const Vec3 centre{{1.61, 0.5, 0.5}};
    for (std::size_t s = 0; s < e.size(); ++s) {
        EXPECT_LE(longestEdge(e, s), dp * (1 + 1e-12));
        EXPECT_GT(dot(centre - e.centre[s], e.normal[s]), 0);
        EXPECT_LT(e.centre[s][2], 1 - 1e-9);   // nothing on the open top
    }
    // Closed on all faces: the normals of a closed surface integrate to zero.
    BoundaryElementSet<3> closed;
    geometry::appendBoxTankElements<3>("box", Vec3{{0, 0, 0}}, Vec3{{1, 2, 3}}, 0, 0.37, closed);
    Vec3 sum = Vec3::zero();
    for (std::size_t s = 0; s < closed.size(); ++s) sum += closed.normal[s] * closed.area[s];
    EXPECT_NEAR(norm(sum), 0, 1e-12);
    EXPECT_NEAR(totalArea(closed), 2 * (2 + 3 + 6), 1e-11);
}

// A tessellated sphere as an obstacle (fluid outside): the subdivided elements keep the
// mesh's outward normals (out of the solid, into the fluid), add up to the mesh area to
// round-off, and are at most dp across.
TEST(BoundaryElements, SphereSurface) {
    const auto sphere = test::icosphere(0.3, 6, {1, 1, 1});
    const double dp = 0.02;
    BoundaryElementSet<3> e;
    const auto patch = geometry::appendSurfaceElements(sphere, dp, e);
    EXPECT_EQ(e.patches.at(std::size_t(patch)), "sphere");
    expectConsistent(e);
    EXPECT_GT(e.size(), 4 * sphere.triangles.size());   // the mesh's edges are ~0.07 > dp
    EXPECT_NEAR(totalArea(e), test::meshArea(sphere), 1e-12 * test::meshArea(sphere));
    const Vec3 c{{1, 1, 1}};
    for (std::size_t s = 0; s < e.size(); ++s) {
        EXPECT_LE(longestEdge(e, s), dp * (1 + 1e-12));
        const Vec3 radial = (e.centre[s] - c) * (1 / norm(e.centre[s] - c));
        EXPECT_GT(dot(radial, e.normal[s]), 0.99);   // chord triangles: nearly radial
    }
}

// Polylines: a closed CCW polygon (an obstacle, normals outward) and an open wall line.
TEST(BoundaryElements, Polylines2D) {
    geometry::Polyline2D tri{"wedge", {{0, 0}, {1, 0}, {0, 0.5}}, true};
    BoundaryElementSet<2> e;
    geometry::appendPolylineElements(tri, 0.07, e);
    expectConsistent(e);
    EXPECT_NEAR(totalArea(e), 1 + 0.5 + std::sqrt(1.25), 1e-13);
    const Vec2 inside{{0.2, 0.1}};
    for (std::size_t s = 0; s < e.size(); ++s) {
        EXPECT_LE(e.area[s], 0.07 * (1 + 1e-12));
        EXPECT_LT(dot(inside - e.centre[s], e.normal[s]), 0);   // out of the solid
    }
    // Segments of one edge are equal: ceil(1/0.07) = 15 of 1/15.
    EXPECT_NEAR(e.area[0], 1.0 / 15, 1e-15);
    geometry::Polyline2D line{"floor", {{2, 0}, {0, 0}}, false};   // right normal = +y
    BoundaryElementSet<2> f;
    geometry::appendPolylineElements(line, 0.5, f);
    ASSERT_EQ(f.size(), 4u);
    for (std::size_t s = 0; s < f.size(); ++s) EXPECT_NEAR(f.normal[s][1], 1, 1e-15);
    EXPECT_THROW(geometry::appendPolylineElements(line, 0, f), RunError);
}

// Box walls from the dictionary; another kind without surfaces is an input error naming
// the file and the entry.
TEST(BoundaryElements, FromSettings) {
    PreProcessSettings pre;
    pre.dp = 0.05;
    WallSpec w;
    w.name = "tank";
    w.kind = "box";
    w.box.max = {1, 0.5, 0};
    w.openFaces = faceYMax;
    pre.walls.push_back(w);
    const auto e = geometry::buildBoxWallElements<2>(pre, "system/preProcessDict");
    EXPECT_NEAR(totalArea(e), 2, 1e-13);
    ASSERT_EQ(e.patches.size(), 1u);
    EXPECT_EQ(e.patches[0], "tank");
    pre.walls[0].kind = "stl";
    pre.walls[0].line = 7;
    try {
        geometry::buildBoxWallElements<2>(pre, "system/preProcessDict");
        FAIL() << "no error";
    } catch (const InputError& err) {
        EXPECT_EQ(err.line(), 7);
        EXPECT_NE(std::string(err.what()).find("walls.tank"), std::string::npos) << err.what();
    }
}
