// The variable-h pair loop with LUST walls (ForceEvaluationVariableH.h with LustWalls,
// boundary/LustFictitiousVariableH.h): with uniform h and m it is the uniform LUST loop, and a
// refined particle next to a flat floor keeps the fictitious particles counted by hand below,
// with the hydrostatic densities, the masses rho_k dp_i^2 and the kernel at its own h.
#include "boundary/LustBoundary.h"
#include "boundary/LustFictitiousVariableH.h"
#include "kernels/WendlandC2.h"
#include "physics/ForceModel.h"
#include "physics/ForceModelVariableH.h"
#include "physics/TaitEquationOfState.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace sph;

namespace {

constexpr Real dp = 0.02;
constexpr Real rho0 = 1000, c0 = 20, gammaEos = 7;
const Real B = c0 * c0 * rho0 / gammaEos;   // 57142.857 Pa

PhysicsParameters<2> params() {
    PhysicsParameters<2> prm;
    prm.rho0 = rho0;
    prm.gamma = gammaEos;
    prm.c0 = c0;
    prm.B = B;
    prm.gravity = Vec2{0, -9.81};
    prm.h = 1.3 * dp;
    prm.eta2 = 0.01 * prm.h * prm.h;
    prm.alpha = 0.05;
    prm.nu = 1e-3;
    prm.delta = 0.1;
    return prm;
}

// A 2-D tank corner: floor y = 0 and left wall x = 0, three layers of wall particles on the
// lattice (a + 1/2) dp, normals and distances as sphPreProcess gives them (nearest face, ties to
// the lower axis), and a block of nx x ny fluid particles (depth H = ny dp) moving with random
// velocities (|v| < 0.05 m/s) and jittered by 0.1 dp, hydrostatic (rho(y), masses rho dp^2 as
// sphPreProcess gives them) or at rho0.
struct Corner {
    ParticleSet<2> P;
    BoundaryParticleData<2> walls;
    Vec2 lo{-4 * dp, -4 * dp}, hi;
};

Corner corner(int nx, int ny, bool leftWall, bool hydrostatic) {
    Corner c;
    c.hi = Vec2{(nx + 4) * dp, (ny + 4) * dp};
    const Real H = ny * dp;
    const TaitEquationOfState eos{rho0, gammaEos, B, c0};
    std::int64_t id = 0;
    for (int b = -3; b < ny + 3; ++b)
        for (int a = -3; a < nx + 3; ++a) {
            const Vec2 x{(a + 0.5) * dp, (b + 0.5) * dp};
            const bool left = leftWall && x[0] < 0, floor = x[1] < 0;
            if (!left && !floor) continue;
            const bool useLeft = left && (!floor || -x[0] <= -x[1] + 1e-12);
            c.walls.id.push_back(id);
            c.walls.normal.push_back(useLeft ? Vec2{1, 0} : Vec2{0, 1});
            c.walls.distance.push_back(useLeft ? -x[0] : -x[1]);
            c.P.push_back(x, Vec2{0, 0}, rho0, rho0 * dp * dp, 1.3 * dp, ParticleType::wall, id++);
        }
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int b = 0; b < ny; ++b)
        for (int a = 0; a < nx; ++a) {
            const Vec2 x{(a + 0.5 + 0.1 * u(rng)) * dp, (b + 0.5 + 0.1 * u(rng)) * dp};
            const Real rho = hydrostatic ? eos.density(rho0 * 9.81 * (H - x[1])) : rho0;
            c.P.push_back(x, Vec2{0.05 * u(rng), 0.05 * u(rng)}, rho, rho * dp * dp, 1.3 * dp, ParticleType::fluid,
                          id++);
        }
    return c;
}

// Sorted by the cells of grid (the pair loops' precondition).
void sortByCell(ParticleSet<2>& P, CellGrid<2>& grid) {
    std::vector<std::uint32_t> perm;
    grid.sort(P.x, perm);
    ParticleSet<2> S = P;
    for (std::size_t k = 0; k < perm.size(); ++k) {
        S.x[k] = P.x[perm[k]], S.v[k] = P.v[perm[k]], S.rho[k] = P.rho[perm[k]];
        S.mass[k] = P.mass[perm[k]], S.h[k] = P.h[perm[k]], S.type[k] = P.type[perm[k]];
        S.id[k] = P.id[perm[k]], S.level[k] = P.level[perm[k]];
    }
    P = S;
}

} // namespace

// Uniform h and m (the hydrostatic masses rho dp^2 of sphPreProcess): every particle is
// unrefined, so each takes the uniform LUST's fictitious particles (addLustFictitious, its
// table) and the variable-h loop must give the uniform LUST loop's derivatives. The pair terms
// differ only in the order of floating-point operations (VariableHTest.UniformSceneMatches*:
// 1e-12 of the largest term leaves a factor 1e3 over double's 1e-16 for ~30 neighbours); the
// fictitious parts are the same function of the same inputs, so equal to the bit. With density
// diffusion the density is rho0 everywhere: the variable-h loop's diffusion speed is cbar_ij,
// the uniform loop's c0 (VariableHTest, the same restriction).
void checkUniformAgreement(ViscosityType vt, DensityDiffusionType dd) {
    const auto prm = params();
    Corner c = corner(16, 12, true, dd == DensityDiffusionType::none);
    Schemes sch;
    sch.boundary = BoundaryType::lust;
    sch.densityDiffusion = dd;
    ViscositySettings v;
    v.type = vt;
    v.alpha = prm.alpha;
    v.nu = prm.nu;
    auto uniform = makeForceModel<2>(sch, v, prm);
    auto variable = makeVariableHForceModel<2>(sch, v, prm);
    ASSERT_NE(variable->name().find("LUST walls"), std::string::npos) << variable->name();
    CellGrid<2> grid;
    grid.setup(c.lo, c.hi, uniform->support() * 1.05, 2);
    sortByCell(c.P, grid);
    const TaitEquationOfState eos{rho0, gammaEos, B, c0};
    std::vector<Real> p(c.P.size()), cs(c.P.size());
    for (std::size_t k = 0; k < c.P.size(); ++k) p[k] = eos.pressure(c.P.rho[k]), cs[k] = eos.soundSpeed(c.P.rho[k]);
    LustBoundary<2> lu, lv;
    lu.build(c.P, c.walls, dp, uniform->support(), prm, c.lo, c.hi);
    lv.build(c.P, c.walls, dp, variable->support(), prm, c.lo, c.hi);
    ForceResult<2> ru, rv;
    uniform->evaluate(ForceInput<2>{c.P, p, cs, grid, prm, &lu.input(c.P.size())}, ru);
    variable->evaluate(ForceInput<2>{c.P, p, cs, grid, prm, &lv.input(c.P.size())}, rv);
    Real aScale = 0, dScale = 0;
    int nearWall = 0;
    for (std::size_t i = 0; i < c.P.size(); ++i) {
        aScale = std::max(aScale, norm(ru.acc[i]));
        dScale = std::max(dScale, std::fabs(ru.drho[i]));
        nearWall += norm(lu.wallAcceleration()[i]) > 0;
    }
    ASSERT_GT(dScale, 0);
    EXPECT_GT(nearWall, 40);   // the bottom two rows and the left two columns at least (not vacuous)
    for (std::size_t i = 0; i < c.P.size(); ++i) {
        EXPECT_LT(norm(ru.acc[i] - rv.acc[i]), 1e-12 * aScale) << "particle " << i;
        EXPECT_LT(std::fabs(ru.drho[i] - rv.drho[i]), 1e-12 * dScale) << "particle " << i;
        EXPECT_EQ(lu.wallAcceleration()[i][0], lv.wallAcceleration()[i][0]) << "particle " << i;
        EXPECT_EQ(lu.wallAcceleration()[i][1], lv.wallAcceleration()[i][1]) << "particle " << i;
        if (c.P.type[i] != 0) {   // LUST wall particles stay inert
            EXPECT_EQ(norm(rv.acc[i]), 0);
            EXPECT_EQ(rv.drho[i], 0);
        }
    }
    EXPECT_NEAR(ru.maxMu, rv.maxMu, 1e-12 * ru.maxMu);
    EXPECT_NEAR(ru.maxAcc, rv.maxAcc, 1e-12 * ru.maxAcc);
}

TEST(VariableHLust, UniformSceneMatchesUniformLoopArtificialHydrostatic) {
    checkUniformAgreement(ViscosityType::artificial, DensityDiffusionType::none);
}
TEST(VariableHLust, UniformSceneMatchesUniformLoopArtificialMolteni) {
    checkUniformAgreement(ViscosityType::artificial, DensityDiffusionType::molteni);
}
TEST(VariableHLust, UniformSceneMatchesUniformLoopLaminarFourtakas) {
    checkUniformAgreement(ViscosityType::laminar, DensityDiffusionType::fourtakas);
}

namespace {

// Records every fictitious pair addLustPair hands to the viscosity policy.
struct Recorder {
    std::vector<PairContext<2>>* pairs;
    void addAcceleration(const PairContext<2>& c, Vec2&) const { pairs->push_back(c); }
};

} // namespace

// A level-1 daughter of the square stencil (mass m0/4, h = 0.9 h0) dp_i/2 above a flat floor:
// n_i = 2, dp_i = dp/2 = 0.01, the lattice (j + 1/2) dp_i on both axes (the case cells halved),
// support 2 h_i = 2.34 dp = 4.68 dp_i. With x_i on the lattice, the kept points are the rows
// b = -1..-4 (depth b dp_i below x_i) with a^2 + b^2 < 4.68^2 = 21.90: b = -1: |a| <= 4 (9),
// b = -2: |a| <= 4 (9; 16 + 4 = 20 < 21.9), b = -3: |a| <= 3 (7), b = -4: |a| <= 2 (5): 30; b = -5
// is 5 dp_i > 4.68 dp_i away. (An unrefined particle there keeps 8: LustTest.)
// Fictitious state, rho_i = 1000 (p_i = 0): p_k = rho_i g |b| dp_i = 98.1 |b| Pa, rho_k = rho0 (1 +
// p_k/B)^(1/7): b = -1: 1000.245070, b = -4: 1000.97813 (the uniform test's 2 dp row: the same
// depth 0.04 m); m_k = rho_k dp_i^2; F = F(r, h_i) of a Wendland kernel built at h_i.
// At rest, the fluid particle dp_i/2 above the floor: its fictitious sum of m_k/rho_k W-gradient
// points up (away from the wall) and the continuity term is zero.
TEST(VariableHLust, RefinedParticleAtAFlatFloor) {
    const auto prm = params();
    Corner c = corner(20, 6, false, true);
    LustBoundary<2> lb;
    const WendlandC2<2> k0(prm.h);
    lb.build(c.P, c.walls, dp, k0.support(), prm, c.lo, c.hi);
    const LustInput<2>& L = lb.input(c.P.size());
    const Real dpi = dp / 2, hi = 0.9 * prm.h, si = prm.h / hi, sFi = si * si * si * si;
    const Real mi = rho0 * dp * dp / 4;
    EXPECT_EQ(lustRefinement<2>(mi, L.rho0 * L.volume), 2);
    EXPECT_EQ(lustRefinement<2>(1.0007 * rho0 * dp * dp / 4, L.rho0 * L.volume), 2);   // hydrostatic mass
    EXPECT_EQ(lustRefinement<2>(1.0007 * rho0 * dp * dp, L.rho0 * L.volume), 1);
    const Vec2 xi{0.205, 0.5 * dpi};   // 0.205 = (20 + 1/2) dp_i: on the refined lattice
    const TaitEquationOfState eos{rho0, gammaEos, B, c0};
    std::vector<PairContext<2>> pairs;
    const Recorder rec{&pairs};
    Vec2 a = Vec2::zero();
    Real drho = 0, mu = 0;
    addLustFictitiousVariableH<2>(L, 0, k0, k0.support(), si, sFi, mi, rec, eos, 0.01 * hi * hi, hi, xi, Vec2{0, 0},
                                  rho0, 0.0, c0, a, drho, mu);
    ASSERT_EQ(pairs.size(), 30u);
    int perRow[5] = {0, 0, 0, 0, 0};
    const WendlandC2<2> ki(hi);
    const Real rhoRow[5] = {0, 1000.245070, 0, 0, 1000.97813};
    for (const auto& q : pairs) {
        // x_ik = x_i - x_k: (-a dp_i, |b| dp_i)
        const Real b = q.xij[1] / dpi, aa = q.xij[0] / dpi;
        ASSERT_NEAR(b, std::round(b), 1e-9);
        ASSERT_NEAR(aa, std::round(aa), 1e-9);
        const int row = int(std::lround(b));
        ASSERT_GE(row, 1);
        ASSERT_LE(row, 4);
        ++perRow[row];
        const Real rhok = eos.density(rho0 * 9.81 * row * dpi);
        EXPECT_NEAR(q.rhoj, rhok, 1e-9 * rho0);   // the loop's Tait series: 1e-9 rho_i
        if (rhoRow[row] > 0) {
            EXPECT_NEAR(q.rhoj, rhoRow[row], 2e-5);
        }
        EXPECT_NEAR(q.mj, q.rhoj * dpi * dpi, 1e-15);
        EXPECT_NEAR(q.F, ki.F(std::sqrt(q.r2)), 1e-12 * std::fabs(ki.F(std::sqrt(q.r2))));
    }
    EXPECT_EQ(perRow[1], 9);
    EXPECT_EQ(perRow[2], 9);
    EXPECT_EQ(perRow[3], 7);
    EXPECT_EQ(perRow[4], 5);
    EXPECT_EQ(drho, 0);
    EXPECT_GT(a[1], 0);   // pushed away from the floor
    EXPECT_NEAR(a[0], 0, 1e-9 * a[1]);   // symmetric stencil: no lateral push
    EXPECT_EQ(L.wallAcc[0][1], a[1]);
    // Far from the floor (phi >= support_i = 2.34 dp): nothing.
    pairs.clear();
    Vec2 a2 = Vec2::zero();
    addLustFictitiousVariableH<2>(L, 0, k0, k0.support(), si, sFi, mi, rec, eos, 0.01 * hi * hi, hi,
                                  Vec2{0.205, 2.35 * dp}, Vec2{0, 0}, rho0, 0.0, c0, a2, drho, mu);
    EXPECT_EQ(pairs.size(), 0u);
    EXPECT_EQ(norm(a2), 0);
}

// The same daughter in 3-D (the cube stencil's m0/8: n_i = 2, dp_i = dp/2; h_i = 0.9 h0,
// support 4.68 dp_i) dp_i/2 above a flat floor: in row b (depth b dp_i below x_i) the lattice
// points with a^2 + c^2 < 21.90 - b^2, Gauss's circle counts N(20) = 69, N(17) = 57, N(12) = 37,
// N(5) = 21 for b = 1..4: 184 in all.
TEST(VariableHLust, RefinedParticleAtAFlatFloor3D) {
    PhysicsParameters<3> prm;
    prm.rho0 = rho0, prm.gamma = gammaEos, prm.c0 = c0, prm.B = B;
    prm.gravity = Vec3{0, 0, -9.81};
    prm.h = 1.3 * dp;
    prm.eta2 = 0.01 * prm.h * prm.h;
    ParticleSet<3> P;
    BoundaryParticleData<3> walls;
    std::int64_t id = 0;
    for (int r = -3; r < 0; ++r)
        for (int b = -3; b < 14; ++b)
            for (int a = -3; a < 14; ++a) {
                const Vec3 x{(a + 0.5) * dp, (b + 0.5) * dp, (r + 0.5) * dp};
                walls.id.push_back(id);
                walls.normal.push_back(Vec3{0, 0, 1});
                walls.distance.push_back(-x[2]);
                P.push_back(x, Vec3{0, 0, 0}, rho0, rho0 * dp * dp * dp, prm.h, ParticleType::wall, id++);
            }
    const WendlandC2<3> k0(prm.h);
    LustBoundary<3> lb;
    lb.build(P, walls, dp, k0.support(), prm, Vec3{-4 * dp, -4 * dp, -4 * dp}, Vec3{15 * dp, 15 * dp, 8 * dp});
    const LustInput<3>& L = lb.input(P.size());
    const Real dpi = dp / 2, hi = 0.9 * prm.h, si = prm.h / hi, sFi = si * si * si * si * si;
    const Real mi = rho0 * dp * dp * dp / 8;
    ASSERT_EQ(lustRefinement<3>(mi, L.rho0 * L.volume), 2);
    struct Count {
        int* perRow;
        Real dpi;
        Real* mass;
        void addAcceleration(const PairContext<3>& c, Vec3&) const {
            ++perRow[int(std::lround(c.xij[2] / dpi))];
            *mass += c.mj / c.rhoj;
        }
    };
    int perRow[6] = {0, 0, 0, 0, 0, 0};
    Real volume = 0;
    const Count rec{perRow, dpi, &volume};
    const TaitEquationOfState eos{rho0, gammaEos, B, c0};
    Vec3 a = Vec3::zero();
    Real drho = 0, mu = 0;
    addLustFictitiousVariableH<3>(L, 0, k0, k0.support(), si, sFi, mi, rec, eos, 0.01 * hi * hi, hi,
                                  Vec3{0.105, 0.105, 0.5 * dpi}, Vec3{0, 0, 0}, rho0, 0.0, c0, a, drho, mu);
    EXPECT_EQ(perRow[0], 0);
    EXPECT_EQ(perRow[1], 69);
    EXPECT_EQ(perRow[2], 57);
    EXPECT_EQ(perRow[3], 37);
    EXPECT_EQ(perRow[4], 21);
    EXPECT_EQ(perRow[5], 0);
    EXPECT_NEAR(volume, 184 * dpi * dpi * dpi, 1e-12 * volume);   // m_k / rho_k = dp_i^3 each
    EXPECT_GT(a[2], 0);
}

// Momentum balance on a two-resolution scene at LUST walls: the fluid-fluid pair terms of the
// variable-h loop cancel in pairs (antisymmetric, ForceEvaluationVariableH.h) and the wall
// particles are inert, so sum_i m_i (a_i - g) = sum_i m_i a_i^wall over the fluid, the
// fictitious particles' share (the force on the walls, reversed), to round-off of the largest
// term (1e-12 of sum_i m_i |a_i|). The right half of the corner block's bottom four rows is split
// into square-stencil daughters (x +- dp/4 on both axes, m/4, h = 0.9 h0, level 1), so refined
// particles sit next to the floor.
TEST(VariableHLust, TwoResolutionSceneWallMomentumBalance) {
    const auto prm = params();
    Corner c = corner(16, 12, true, true);
    ParticleSet<2> Q;
    int refinedAtWall = 0;
    std::int64_t nextId = 100000;
    for (std::size_t i = 0; i < c.P.size(); ++i) {
        const bool split = c.P.type[i] == 0 && c.P.x[i][0] > 8 * dp && c.P.x[i][1] < 4 * dp;
        if (!split) {
            Q.push_back(c.P.x[i], c.P.v[i], c.P.rho[i], c.P.mass[i], c.P.h[i], ParticleType(c.P.type[i]), c.P.id[i]);
            continue;
        }
        for (int q = 0; q < 4; ++q) {
            const Vec2 o{(q % 2 ? 0.25 : -0.25) * dp, (q / 2 ? 0.25 : -0.25) * dp};
            Q.push_back(c.P.x[i] + o, c.P.v[i], c.P.rho[i], c.P.mass[i] / 4, 0.9 * prm.h, ParticleType::fluid,
                        nextId++, 1);
        }
    }
    c.P = Q;
    Schemes sch;
    sch.boundary = BoundaryType::lust;
    ViscositySettings v;
    v.alpha = prm.alpha;
    auto model = makeVariableHForceModel<2>(sch, v, prm);
    CellGrid<2> grid;
    grid.setup(c.lo, c.hi, model->support() * 1.05, 4);
    sortByCell(c.P, grid);
    const TaitEquationOfState eos{rho0, gammaEos, B, c0};
    std::vector<Real> p(c.P.size()), cs(c.P.size());
    for (std::size_t k = 0; k < c.P.size(); ++k) p[k] = eos.pressure(c.P.rho[k]), cs[k] = eos.soundSpeed(c.P.rho[k]);
    LustBoundary<2> lb;
    lb.build(c.P, c.walls, dp, model->support(), prm, c.lo, c.hi);
    ForceResult<2> r;
    model->evaluate(ForceInput<2>{c.P, p, cs, grid, prm, &lb.input(c.P.size())}, r);
    Vec2 lhs = Vec2::zero(), rhs = Vec2::zero();
    Real scale = 0;
    for (std::size_t i = 0; i < c.P.size(); ++i) {
        if (c.P.type[i] != 0) {
            EXPECT_EQ(norm(r.acc[i]), 0);
            EXPECT_EQ(r.drho[i], 0);
            continue;
        }
        lhs += c.P.mass[i] * (r.acc[i] - prm.gravity);
        rhs += c.P.mass[i] * lb.wallAcceleration()[i];
        scale += c.P.mass[i] * norm(r.acc[i]);
        refinedAtWall += c.P.level[i] == 1 && norm(lb.wallAcceleration()[i]) > 0;
    }
    EXPECT_GT(refinedAtWall, 30);   // the daughters of the bottom two rows at least (not vacuous)
    EXPECT_LT(norm(lhs - rhs), 1e-12 * scale) << lhs[0] << " " << lhs[1] << " vs " << rhs[0] << " " << rhs[1];
    // the floor holds the fluid up: the walls' push is about the weight (the block is not at
    // rest in detail: random velocities, a lattice jitter, the split)
    EXPECT_GT(rhs[1], 0);
}
