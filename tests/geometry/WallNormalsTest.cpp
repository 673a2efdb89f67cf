// Wall normals and distances of box tanks (core/BoundaryParticleData.h, docs/preprocessing.md
// "Wall normals"), against the analytic answer: a particle (k + 1/2) dp beyond one inner face
// has that face's inward normal and distance (k + 1/2) dp; at edges and corners the face whose
// plane is nearest wins, equal distances go to the lowest axis.

#include "geometry/InitialParticles.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sph;
using namespace sph::geometry;

namespace {

PreProcessSettings tank(int dim, double dp, unsigned open = 0) {
    PreProcessSettings pre;
    pre.dp = dp;
    WallSpec w;
    w.name = "tank";
    w.kind = "box";
    w.box.min = {0, 0, 0};
    w.box.max = {1, 0.6, dim == 3 ? 0.4 : 0};
    w.openFaces = open;
    pre.walls.push_back(w);
    FluidSpec f;
    f.name = "water";
    f.kind = "fillBelow";
    f.level = dim == 3 ? 0.2 : 0.3;
    pre.fluids.push_back(f);
    return pre;
}

PhysicalProperties water(int dim) {
    PhysicalProperties p;
    p.dimension = dim;
    p.rho0 = 1000;
    p.gravity = dim == 2 ? Vector3{0, -9.81, 0} : Vector3{0, 0, -9.81};
    return p;
}

// The expected answer from the particle's position alone, written independently of
// BoxWall::nearestSurface: per axis the distance beyond the face (or -1 if within the slab).
template <int D>
void expectAnalytic(const InitialParticles<D>& r, const Vector3& min, const Vector3& max) {
    ASSERT_EQ(r.boundary.size(), r.nWall);
    std::size_t corners = 0;
    for (std::size_t i = 0; i < r.nWall; ++i) {
        const Vec<D>& x = r.particles.x[i];
        EXPECT_EQ(r.boundary.id[i], r.particles.id[i]);
        double best = 1e300;
        int axis = -1;
        double sign = 0;
        int beyond = 0;
        for (int k = 0; k < D; ++k) {
            if (x[k] < min[k]) {
                ++beyond;
                if (min[k] - x[k] < best - 1e-9) best = min[k] - x[k], axis = k, sign = 1;
            }
            if (x[k] > max[k]) {
                ++beyond;
                if (x[k] - max[k] < best - 1e-9) best = x[k] - max[k], axis = k, sign = -1;
            }
        }
        ASSERT_GE(axis, 0) << "wall particle " << i << " inside the tank";
        corners += beyond > 1;
        for (int k = 0; k < D; ++k)
            EXPECT_EQ(r.boundary.normal[i][k], k == axis ? sign : 0.0) << "particle " << i << " axis " << k;
        EXPECT_NEAR(r.boundary.distance[i], best, 1e-12);
        // Distances are (k + 1/2) dp, k < nLayers: the tank is lattice-aligned.
        const double layers = r.boundary.distance[i] / r.dp - 0.5;
        EXPECT_NEAR(layers, std::round(layers), 1e-9);
        EXPECT_LT(layers, r.nLayers);
    }
    EXPECT_GT(corners, 0u);   // the tie rule was exercised
}

} // namespace

TEST(WallNormals, closedTank2D) {
    const auto r = buildInitialParticles<2>(tank(2, 0.05), water(2), Schemes{});
    expectAnalytic<2>(r, {0, 0, 0}, {1, 0.6, 0});
    // A corner particle at equal distance from two faces: the x face (lowest axis) wins.
    bool seen = false;
    for (std::size_t i = 0; i < r.nWall; ++i) {
        const auto& x = r.particles.x[i];
        if (std::abs(x[0] + 0.025) < 1e-9 && std::abs(x[1] + 0.025) < 1e-9) {
            seen = true;
            EXPECT_EQ(r.boundary.normal[i][0], 1.0);
            EXPECT_EQ(r.boundary.normal[i][1], 0.0);
            EXPECT_NEAR(r.boundary.distance[i], 0.025, 1e-12);
        }
    }
    EXPECT_TRUE(seen);
}

TEST(WallNormals, openTank3D) {
    const auto r = buildInitialParticles<3>(tank(3, 0.04, faceZMax), water(3), Schemes{});
    expectAnalytic<3>(r, {0, 0, 0}, {1, 0.6, 0.4});
    for (std::size_t i = 0; i < r.nWall; ++i) EXPECT_NE(r.boundary.normal[i][2], -1.0);   // no top
}
