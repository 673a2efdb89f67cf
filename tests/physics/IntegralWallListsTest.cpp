// The per-cell wall lists of the INTEGRAL boundary pass (IntegralBoundary::setWallLists,
// IntegralInput::wallStart/wallX/wallVolume) and the wall-lattice sum G^w_i of eqs. I-9w, I-10w
// read from them (physics/IntegralWallLatticeSum.h), on a tank at rest with the walls' lattice
// continued (the fluid lattice shaken by up to 0.3 dp, so that particles sit anywhere in their
// cells): the lists hold exactly the wall particles of each cell, in the sorted order, with
// their positions and V_j = m_j/rho_j; G^w_i from them is bit for bit the scan of every particle
// of the stencil cells that skips the fluid (the pair loop's sum before the lists: the same terms
// in the same order, so == and not a tolerance); only the wall-lattice pressure form has them
// built, and the loop refuses to run that form without them.
#include "boundary/IntegralBoundary.h"
#include "core/Settings.h"
#include "geometry/BoundaryElements.h"
#include "kernels/WendlandC2.h"
#include "physics/ArtificialViscosity.h"
#include "physics/DensityDiffusion.h"
#include "physics/ForceEvaluationIntegral.h"
#include "physics/ForceModelIntegral.h"
#include "physics/IntegralWallLatticeSum.h"
#include "physics/TaitEquationOfState.h"
#include "support/SortedScene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

using namespace sph;

namespace {

template <int D>
struct Tank {
    PhysicsParameters<D> prm;
    BoundaryElementSet<D> elements;
    ParticleSet<D> particles;   // unsorted: fluid then wall
    Vec<D> lo, hi;
};

// n^D fluid particles (n^(D-1) x n/2 in the last axis: a free surface) in a box of side n dp,
// the wall lattice nL = ceil(R/dp) layers deep outside it, h/dp 1.3 (the tutorials').
template <int D>
Tank<D> tank(int n, unsigned seed) {
    const Real dp = 0.05, rho0 = 1000, g = 9.81;
    Tank<D> t;
    t.prm.rho0 = rho0;
    t.prm.gamma = 7;
    t.prm.c0 = 20;
    t.prm.B = t.prm.c0 * t.prm.c0 * rho0 / t.prm.gamma;
    t.prm.h = 1.3 * dp;
    t.prm.eta2 = 0.01 * t.prm.h * t.prm.h;
    t.prm.alpha = 0.01;
    t.prm.gravity = Vec<D>::zero();
    t.prm.gravity[D - 1] = -g;
    const Real L = n * dp;
    Vec<D> boxMax;
    for (int a = 0; a < D; ++a) boxMax[a] = L;
    geometry::appendBoxTankElements<D>("tank", Vec<D>::zero(), boxMax, D == 2 ? faceYMax : faceZMax, dp, t.elements);
    for (int a = 0; a < D; ++a) {
        t.lo[a] = -0.3;
        t.hi[a] = L + 0.3;
    }
    const int nL = int(std::ceil(2 * 1.3 - 1e-9));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> shake(-0.3 * dp, 0.3 * dp);
    std::int64_t id = 0;
    const int total = D == 2 ? (n + 2 * nL) * (n + nL) : (n + 2 * nL) * (n + 2 * nL) * (n + nL);
    for (int fluidPass = 1; fluidPass >= 0; --fluidPass)
        for (int k = 0; k < total; ++k) {
            int c[D];
            int rest = k;
            for (int a = 0; a < D; ++a) {
                const int m = a == D - 1 ? n + nL : n + 2 * nL;
                c[a] = rest % m - nL;
                rest /= m;
            }
            bool inside = true;
            for (int a = 0; a < D; ++a) inside &= c[a] >= 0 && c[a] < n;
            if (inside != bool(fluidPass)) continue;
            if (inside && c[D - 1] >= n / 2) continue;   // fluid up to half the box
            Vec<D> x;
            for (int a = 0; a < D; ++a) x[a] = (c[a] + 0.5) * dp + (inside ? shake(rng) : 0);
            const Real vol = std::pow(dp, D);
            t.particles.push_back(x, Vec<D>::zero(), rho0 * (inside ? 1.001 : 1.0), rho0 * vol, t.prm.h,
                                  inside ? ParticleType::fluid : ParticleType::wall, id++);
        }
    return t;
}

template <int D>
void checkListsAndSum(int cellsPerRadius) {
    const Tank<D> t = tank<D>(D == 2 ? 16 : 8, 7u + unsigned(cellsPerRadius));
    const WendlandC2<D> W(t.prm.h);
    CellGrid<D> grid;
    grid.setup(t.lo, t.hi, W.support() * Real(1.05), cellsPerRadius);
    const ParticleSet<D> Q = sph::testing::sortedByCell(grid, t.particles);
    std::vector<Real> p(Q.size(), Real(0)), c(Q.size(), t.prm.c0);
    const TaitEquationOfState eos{t.prm.rho0, t.prm.gamma, t.prm.B, t.prm.c0};
    for (std::size_t i = 0; i < Q.size(); ++i) p[i] = eos.pressure(Q.rho[i]);
    IntegralBoundary<D> b(t.elements, t.lo, t.hi);
    b.setKernel(integralKernel(W));
    b.setWallLists(true);
    const IntegralInput<D>& in = b.update(Q, p, grid, t.prm);
    ASSERT_NE(in.wallStart, nullptr);
    ASSERT_NE(in.wallX, nullptr);
    ASSERT_NE(in.wallVolume, nullptr);

    // the lists: cell by cell, the non-fluid particles of the cell in the sorted order
    const auto& cs = grid.cellStart();
    std::uint32_t q = 0;
    std::size_t nWall = 0;
    for (std::int64_t cell = 0; cell < grid.cellCount(); ++cell) {
        ASSERT_EQ(in.wallStart[cell], q) << "cell " << cell;
        for (std::uint32_t j = cs[std::size_t(cell)]; j < cs[std::size_t(cell) + 1]; ++j) {
            if (Q.type[j] == std::uint8_t(ParticleType::fluid)) continue;
            for (int a = 0; a < D; ++a) ASSERT_EQ(in.wallX[q][a], Q.x[j][a]);
            ASSERT_EQ(in.wallVolume[q], Q.mass[j] / Q.rho[j]);
            ++q;
        }
    }
    ASSERT_EQ(in.wallStart[grid.cellCount()], q);
    for (std::size_t j = 0; j < Q.size(); ++j) nWall += Q.type[j] != std::uint8_t(ParticleType::fluid);
    EXPECT_EQ(std::size_t(q), nWall);

    // G^w_i: the lists' sum against the scan of the cells (the loop's code before the lists),
    // for every fluid particle, including those beyond the walls' reach (G^w = 0 both ways)
    const Real support2 = W.support() * W.support();
    int nonzero = 0;
    for (std::size_t i = 0; i < Q.size(); ++i) {
        if (Q.type[i] != std::uint8_t(ParticleType::fluid)) continue;
        const Vec<D> xi = Q.x[i];
        Vec<D> scan = Vec<D>::zero();
        Real scanPsi = 0;
        grid.forEachNeighbourRange(xi, [&](std::uint32_t jb, std::uint32_t je) {
            for (std::uint32_t j = jb; j < je; ++j) {
                if (Q.type[j] == std::uint8_t(ParticleType::fluid)) continue;
                const Vec<D> xij = xi - Q.x[j];
                const Real r2 = norm2(xij);
                if (r2 < support2) {
                    scan += (Q.mass[j] / Q.rho[j] * W.F(std::sqrt(r2))) * xij;
                    scanPsi += Q.mass[j] / Q.rho[j] * W.W(std::sqrt(r2));
                }
            }
        });
        Real psi = -1;
        const Vec<D> lists = wallLatticeSum<D>(grid, in.wallStart, in.wallX, in.wallVolume, W, support2, xi, psi);
        for (int a = 0; a < D; ++a) ASSERT_EQ(lists[a], scan[a]) << "particle " << i << " axis " << a;
        // the guard's coverage the same way (to round-off: the two loops may contract a*b + c
        // into one fused multiply-add differently)
        ASSERT_NEAR(psi, scanPsi, 1e-14 * std::max(Real(1), scanPsi)) << "particle " << i;
        nonzero += norm2(scan) > 0;
    }
    std::printf("  %d-D, %d cell(s) per support: %zu wall particles listed, G^w != 0 for %d fluid particles, all bit-identical\n",
                D, cellsPerRadius, nWall, nonzero);
    // the comparison is not vacuous: the first rows (nL = 3 layers of wall within 2h = 2.6 dp)
    EXPECT_GT(nonzero, D == 2 ? 40 : 150);
}

} // namespace

TEST(IntegralWallLists, SumMatchesTheScanOfTheCells2D) {
    checkListsAndSum<2>(1);
    checkListsAndSum<2>(2);   // sphFoam's grid: two cells per support
}

TEST(IntegralWallLists, SumMatchesTheScanOfTheCells3D) {
    checkListsAndSum<3>(1);
    checkListsAndSum<3>(2);
}

// Only the wall-lattice form asks for the lists (the symmetric form runs none of it), and the
// loop of that form refuses an input without them instead of reading null pointers.
TEST(IntegralWallLists, OnlyTheWallLatticeFormBuildsThem) {
    const Tank<2> t = tank<2>(12, 3u);
    Schemes s;
    s.boundary = BoundaryType::integral;
    s.densityDiffusion = DensityDiffusionType::none;
    ViscositySettings vs;
    const WendlandC2<2> W(t.prm.h);
    CellGrid<2> grid;
    grid.setup(t.lo, t.hi, W.support() * Real(1.05), 2);
    const ParticleSet<2> Q = sph::testing::sortedByCell(grid, t.particles);
    std::vector<Real> p(Q.size(), Real(100)), c(Q.size(), t.prm.c0);
    for (IntegralPressureForm form : {IntegralPressureForm::symmetric, IntegralPressureForm::wallLattice}) {
        IntegralBoundary<2> b(t.elements, t.lo, t.hi);
        const auto model = makeIntegralForceModel<2>(s, vs, t.prm, &b, form);
        const IntegralInput<2>& in = b.update(Q, p, grid, t.prm);
        EXPECT_EQ(in.wallStart != nullptr, form == IntegralPressureForm::wallLattice);
        EXPECT_EQ(in.wallX != nullptr, form == IntegralPressureForm::wallLattice);
        ForceResult<2> out;
        model->evaluate(ForceInput<2>{Q, p, c, grid, t.prm, nullptr}, out);   // runs with either form
        EXPECT_EQ(out.acc.size(), Q.size());
    }
    IntegralBoundary<2> bare(t.elements, t.lo, t.hi);   // no setWallLists
    bare.setKernel(integralKernel(W));
    const IntegralInput<2>& in = bare.update(Q, p, grid, t.prm);
    ForceResult<2> out;
    EXPECT_THROW((evaluateForcesIntegral<2, IntegralWallLatticePressure>(ForceInput<2>{Q, p, c, grid, t.prm, nullptr}, in, W,
                                                                         ArtificialViscosity{t.prm.alpha, t.prm.h},
                                                                         NoDensityDiffusion{}, out, bare.gradGamma().data())),
                 std::logic_error);
}
