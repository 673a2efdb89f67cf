// The per-cell candidate lists of the 3-D INTEGRAL element loop (boundary/IntegralElementCells.h):
// the loop's sums are those of the element-grid stencil only if every element within reach of
// a particle is on its cell's list, in increasing slot order. Checked against brute force on
// random spheres and points, including points on cell faces and outside the grid.
#include "boundary/IntegralElementCells.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace sph;

namespace {

struct Scene {
    std::vector<Vec3> centre;
    std::vector<Real> reach2;
    Vec3 lo{{-0.3, -0.3, -0.3}}, hi{{2.3, 1.3, 1.3}};
    Real L = 0.2;   // largest reach
};

Scene randomScene(unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<Real> ux(0, 2), uy(0, 1), ur(0.05, 0.2);
    Scene s;
    for (int k = 0; k < 3000; ++k) {
        s.centre.push_back(Vec3{{ux(rng), uy(rng), uy(rng)}});
        const Real r = ur(rng);
        s.reach2.push_back(r * r);
    }
    return s;
}

} // namespace

// Every slot whose reach sphere holds x is on the list of x's cell; lists strictly increasing.
TEST(IntegralElementCells, ListsHoldEveryElementInReachInSlotOrder) {
    const Scene s = randomScene(7);
    integral::ElementCells cells;
    cells.build(s.lo, s.hi, Real(0.5) * s.L, s.centre, s.reach2);
    for (std::size_t c = 0; c + 1 < cells.start.size(); ++c)
        for (std::uint32_t q = cells.start[c] + 1; q < cells.start[c + 1]; ++q)
            ASSERT_LT(cells.slot[q - 1], cells.slot[q]) << "cell " << c;

    std::mt19937_64 rng(11);
    // points in and around the grid (beyond it by up to 0.5: clamped into the edge cells)
    std::uniform_real_distribution<Real> px(-0.8, 2.8), py(-0.8, 1.8);
    std::vector<Vec3> points;
    for (int i = 0; i < 20000; ++i) points.push_back(Vec3{{px(rng), py(rng), py(rng)}});
    // points on cell faces, edges and corners: the truncation of (x - lo) / cell may put them in
    // either neighbour, the lists must hold for both
    std::uniform_int_distribution<int> ci(0, 20);
    for (int i = 0; i < 5000; ++i) {
        Vec3 x;
        for (int a = 0; a < 3; ++a) x[a] = cells.lo[a] + ci(rng) * cells.cell;
        if (i % 3 == 1) x[0] = px(rng);   // faces and edges, not only corners
        if (i % 3 == 2) x[1] = py(rng);
        points.push_back(x);
    }
    std::size_t inReach = 0, inReachInterior = 0, listedInterior = 0;
    for (const Vec3& x : points) {
        const std::size_t c = cells.cellOf(x);
        const std::uint32_t* b = cells.slot.data() + cells.start[c];
        const std::uint32_t* e = cells.slot.data() + cells.start[c + 1];
        // interior: at least the largest reach inside the spheres' box (uniform density around)
        const bool interior = x[0] > s.L && x[0] < 2 - s.L && x[1] > s.L && x[1] < 1 - s.L && x[2] > s.L && x[2] < 1 - s.L;
        if (interior) listedInterior += std::size_t(e - b);
        for (std::size_t k = 0; k < s.centre.size(); ++k) {
            if (!(norm2(x - s.centre[k]) < s.reach2[k])) continue;
            ++inReach;
            inReachInterior += interior;
            ASSERT_TRUE(std::binary_search(b, e, std::uint32_t(k))) << "slot " << k << " missing from cell " << c;
        }
    }
    // not vacuous: about 17 spheres hold a point inside their box (1500 per m^3 of mean volume
    // 4/3 pi E[r^3] = 0.011 m^3), and about a tenth of the points lie there
    EXPECT_GT(inReach, 10000u);
    ASSERT_GT(inReachInterior, 1000u);
    // Candidates per sphere holding the point, inside: a cell of a = L/2 lists a sphere of
    // radius r if its centre lies in the cell grown by r, Steiner's volume a^3 + 6 a^2 r +
    // 3 pi a r^2 + 4/3 pi r^3, against the ball's 4/3 pi r^3 for holding the point; the means over
    // r uniform in [L/4, L] give 3.25 (the element grid's 27 cells, 3L on a side, would give
    // 19.4 for these small spheres). Bound 4 (the sampling error over some 10^4 pairs is a few
    // per cent): a list that also held spheres not meeting its cell would exceed it.
    const Real ratio = Real(listedInterior) / Real(inReachInterior);
    std::printf("candidates per sphere in reach, interior: %.3f (Steiner: 3.25)\n", ratio);
    EXPECT_LT(ratio, Real(4));
    EXPECT_GT(ratio, Real(2.5));   // and not fewer than the geometry allows: the count is what it claims
}

// A list holds only spheres that meet its cell (grown by the build's margins): no candidate
// that could never be within reach of a particle in the cell.
TEST(IntegralElementCells, ListsHoldOnlySpheresMeetingTheCell) {
    const Scene s = randomScene(3);
    integral::ElementCells cells;
    cells.build(s.lo, s.hi, Real(0.5) * s.L, s.centre, s.reach2);
    std::size_t checked = 0;
    for (int z = 0; z < cells.n[2]; ++z)
        for (int y = 0; y < cells.n[1]; ++y)
            for (int x = 0; x < cells.n[0]; ++x) {
                const int ic[3] = {x, y, z};
                const std::size_t c = (std::size_t(z) * cells.n[1] + y) * cells.n[0] + x;
                for (std::uint32_t q = cells.start[c]; q < cells.start[c + 1]; ++q) {
                    const std::uint32_t k = cells.slot[q];
                    Real d2 = 0;
                    for (int a = 0; a < 3; ++a) {
                        const Real b0 = ic[a] == 0 ? -HUGE_VAL : cells.lo[a] + ic[a] * cells.cell;
                        const Real b1 = ic[a] == cells.n[a] - 1 ? HUGE_VAL : cells.lo[a] + (ic[a] + 1) * cells.cell;
                        const Real v = s.centre[k][a];
                        const Real g = v < b0 ? b0 - v : (v > b1 ? v - b1 : Real(0));
                        d2 += g * g;
                    }
                    // the build's margins: 1e-9 of the cell on each side, 1e-9 of reach^2
                    const Real L = std::sqrt(s.reach2[k] * (1 + Real(1e-9))) + Real(2e-9) * cells.cell;
                    ASSERT_LT(d2, L * L) << "slot " << k << " in cell " << c;
                    ++checked;
                }
            }
    EXPECT_GT(checked, 100000u);
}
