// LUST (boundary/): the signed-distance grid, the stencil a fluid particle keeps next to a flat
// wall and in a corner (counted by hand below), the fictitious densities, and the pair loop's
// fictitious sum against the same sum over real particles placed where the fictitious ones are.
#include "boundary/LustBoundary.h"
#include "boundary/LustFictitious.h"
#include "kernels/WendlandC2.h"
#include "physics/ArtificialViscosity.h"
#include "physics/ForceModel.h"
#include "physics/TaitEquationOfState.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

using namespace sph;

namespace {

constexpr Real dp = 0.02;
constexpr Real rho0 = 1000, c0 = 20, gammaEos = 7;
const Real B = c0 * c0 * rho0 / gammaEos;   // 57142.857 Pa

template <int D>
PhysicsParameters<D> params() {
    PhysicsParameters<D> prm;
    prm.rho0 = rho0;
    prm.gamma = gammaEos;
    prm.c0 = c0;
    prm.B = B;
    prm.gravity = Vec<D>::zero();
    prm.gravity[D - 1] = -9.81;
    prm.h = 1.3 * dp;
    prm.eta2 = 0.01 * prm.h * prm.h;
    prm.alpha = 0.05;
    prm.nu = 1e-3;
    return prm;
}

// Wall particles of a lattice-aligned tank with inner faces at 0 on every axis that `faces`
// names (bit k: the face x_k = 0), three layers thick, lattice points (i + 1/2) dp; every
// point within [-3 dp, L] on each axis that lies beyond at least one named face. Normals and
// distances as sphPreProcess gives them (geometry/WallGeometry.h): the nearest face's plane,
// ties to the lowest axis.
template <int D>
void tankWalls(unsigned faces, Real L, std::vector<Vec<D>>& x, BoundaryParticleData<D>& data) {
    const int n0 = -3, n1 = int(std::lround(L / dp));
    int idx[D];
    for (int k = 0; k < D; ++k) idx[k] = n0;
    for (;;) {
        Vec<D> p;
        int best = -1;
        Real d = 0;
        for (int k = 0; k < D; ++k) {
            p[k] = (idx[k] + 0.5) * dp;
            if ((faces >> k) & 1u && p[k] < 0 && (best < 0 || -p[k] < d - 1e-9)) best = k, d = -p[k];
        }
        if (best >= 0) {
            Vec<D> nrm = Vec<D>::zero();
            nrm[best] = 1;
            data.id.push_back(std::int64_t(x.size()));
            data.normal.push_back(nrm);
            data.distance.push_back(d);
            x.push_back(p);
        }
        int k = 0;
        while (k < D && ++idx[k] >= n1) idx[k++] = n0;
        if (k == D) break;
    }
}

template <int D>
WallDistanceField<D> tankField(unsigned faces, Real L) {
    std::vector<Vec<D>> x;
    BoundaryParticleData<D> data;
    tankWalls<D>(faces, L, x, data);
    Vec<D> lo, hi;
    for (int k = 0; k < D; ++k) lo[k] = -4 * dp, hi[k] = L + dp;
    WallDistanceField<D> f;
    f.build(x, data.normal, data.distance, lo, hi, 0.5 * dp, 2 * 2.6 * dp + dp, 0.5 * dp);
    return f;
}

// The loop's selection (boundary/LustFictitious.h): lattice points around the lattice point
// nearest to x_i, inside the support (2.6 dp), in the solid.
template <int D>
LustInput<D> input(const WallDistanceField<D>& f, const LustStencil<D>& s) {
    LustInput<D> L;
    L.field = &f;
    L.offset = s.offset.data();
    L.count = int(s.offset.size());
    L.anchor = Vec<D>::zero();
    for (int k = 0; k < D; ++k) L.anchor[k] = 0.5 * dp;
    L.dp = dp;
    L.support2 = 2.6 * dp * 2.6 * dp;
    L.selfR2 = 1e-18 * L.support2;
    const auto prm = params<D>();
    L.rho0 = prm.rho0;
    L.B = prm.B;
    L.invGamma = 1 / prm.gamma;
    L.gravity = prm.gravity;
    return L;
}

template <int D>
LustStencil<D> stencil() {
    return makeLustStencil<D>(dp, 2.6 * dp + 0.5 * std::sqrt(Real(D)) * dp + 1e-9 * dp, true);
}

template <int D>
int keptCount(const WallDistanceField<D>& f, const LustStencil<D>& s, const Vec<D>& xi) {
    const LustInput<D> L = input(f, s);
    const Vec<D> c = lustCentre(L, xi);
    int n = 0;
    for (const auto& o : s.offset) {
        const Real r2 = norm2(xi - (c + o));
        n += f.value(c + o) < 0 && r2 < L.support2 && r2 > L.selfR2;
    }
    return n;
}

// Flat floor y = 0: phi is the height, exactly (float storage: 1e-7 m), at nodes and between.
TEST(LustField, FlatFloorIsTheHeight) {
    const auto f = tankField<2>(0b10, 0.4);
    for (Real x : {0.05, 0.1234, 0.2}) {
        for (Real y : {-0.05, -0.011, -0.003, 0.0, 0.004, 0.01, 0.0301, 0.05}) {
            EXPECT_NEAR(f.value(Vec2{x, y}), y, 1e-7) << x << " " << y;
        }
    }
    // beyond reach from any surface point: the cap, +reach
    EXPECT_NEAR(f.value(Vec2{0.2, 0.39}), f.reach(), 1e-6);
}

// Concave corner of a 2-D tank (floor y = 0 and left wall x = 0): positive in the fluid
// quadrant, negative in both walls and in the corner block, the distance to the nearer face.
TEST(LustField, CornerSigns) {
    const auto f = tankField<2>(0b11, 0.4);
    EXPECT_NEAR(f.value(Vec2{0.01, 0.03}), 0.01, 1e-7);
    EXPECT_NEAR(f.value(Vec2{0.03, 0.01}), 0.01, 1e-7);
    EXPECT_NEAR(f.value(Vec2{-0.02, 0.002}), -0.02, 1e-7);    // in the left wall, just above the floor plane
    EXPECT_NEAR(f.value(Vec2{0.002, -0.02}), -0.02, 1e-7);    // in the floor, just right of the wall plane
    EXPECT_LT(f.value(Vec2{-0.01, -0.01}), 0);                // corner block
    EXPECT_LT(f.value(Vec2{-0.03, -0.045}), 0);
}

// The stencil of a particle on a lattice point, h = 1.3 dp, Wendland support 2h = 2.6 dp: the
// offsets (a, b) dp with 0 < a^2 + b^2 < 6.76, i.e. a, b in -2..2 without the four (+-2, +-2) and
// the centre: 25 - 4 - 1 = 20 in 2-D. In 3-D: c = 0: 21 - 1 = 20; c = +-1: a^2 + b^2 <= 5: 21
// each; c = +-2: a^2 + b^2 <= 2: 9 each; 20 + 42 + 18 = 80. The anchored table reaches
// 2.6 dp + dp sqrt(D)/2 (3.31 dp in 2-D: a^2 + b^2 <= 10, 37 points; the support test keeps 20).
TEST(LustStencil, CountInsideTheSupport) {
    EXPECT_EQ(makeLustStencil<2>(dp, 2.6 * dp, false).offset.size(), 20u);
    EXPECT_EQ(makeLustStencil<3>(dp, 2.6 * dp, false).offset.size(), 80u);
    EXPECT_EQ(stencil<2>().offset.size(), 37u);
}

// A fluid particle dp/2 above a flat floor (where sphPreProcess puts the first row) keeps the
// offsets with b <= -1: b = -1, a in -2..2 (a^2 + 1 <= 5): 5; b = -2, a in -1..1 (a^2 + 4 < 6.76):
// 3; 8 in all. At 3dp/2 only b = -2 reaches the solid: 3. At 2.6 dp and above: none.
// In 3-D at dp/2: c = -1: 21, c = -2: 9, 30 in all.
// Fictitious state (boundary/LustFictitious.h): p_k = p_i + rho_i g (y_i - y_k), rho_k the Tait
// density of p_k. B = 20^2 1000 / 7 = 57142.857, dp = 0.02.
// rho_i = 1000 (p_i = 0): a row dp below, p_k = 196.2 Pa, rho_k = 1000 (1 + 196.2/B)^(1/7)
//   = 1000.48978; 2 dp below, 392.4 Pa, 1000.97813.
// rho_i = 1005: p_i = B (1.005^7 - 1) = 2030.2513 Pa; dp below, p_k = 2030.2513 + 1005 * 9.81
//   * 0.02 = 2227.4323 Pa, rho_k = 1000 (1 + 2227.4323/B)^(1/7) = 1005.47774 (not 1005.48978:
//   the talk's additive density step would be 2.5 % too large here, 5.8 % at 1.5 m depth with
//   c0 = 38 m/s). Lateral offsets change nothing (g is vertical).
TEST(LustStencil, FlatFloorKeptPointsAndDensities) {
    const auto f = tankField<2>(0b10, 0.4);
    const auto s = stencil<2>();
    EXPECT_EQ(keptCount(f, s, Vec2{0.21, 0.5 * dp}), 8);
    EXPECT_EQ(keptCount(f, s, Vec2{0.21, 1.5 * dp}), 3);
    EXPECT_EQ(keptCount(f, s, Vec2{0.21, 2.6 * dp + 1e-6}), 0);
    // 0.3 dp above the floor, the lattice points below at -0.5 dp and -1.5 dp are 0.8 dp and
    // 1.8 dp lower: a^2 + 0.64 < 6.76 (5) and a^2 + 3.24 < 6.76 (3): 8 again; -2.5 dp is 2.8 dp
    // away, outside the support.
    EXPECT_EQ(keptCount(f, s, Vec2{0.21, 0.3 * dp}), 8);
    // rho_i = 1000: the fictitious rows dp and 2 dp below i
    const LustInput<2> L = input(f, s);
    auto state = [&](Real rhoi, const Vec2& xik) {
        const Real pi = TaitEquationOfState{rho0, gammaEos, B, c0}.pressure(rhoi);
        const Real pk = lustPressure(L, rhoi, pi, xik);
        return std::pair<Real, Real>{pk, lustDensity(L, rhoi, pi, pk)};
    };
    EXPECT_NEAR(state(1000.0, Vec2{0.0, dp}).first, 196.2, 1e-9);
    EXPECT_NEAR(state(1000.0, Vec2{0.0, dp}).second - 1000, 0.48978, 2e-5);
    EXPECT_NEAR(state(1000.0, Vec2{dp, 2 * dp}).first, 392.4, 1e-9);
    EXPECT_NEAR(state(1000.0, Vec2{dp, 2 * dp}).second - 1000, 0.97813, 2e-5);
    EXPECT_NEAR(state(1005.0, Vec2{-2 * dp, dp}).first, 2227.4323, 1e-3);
    EXPECT_NEAR(state(1005.0, Vec2{-2 * dp, dp}).second - 1005, 0.47774, 2e-5);
    // never below p = 0, rho0 (a point of a side wall above a particle at the free surface)
    EXPECT_EQ(state(1000.2, Vec2{dp, -dp}).first, 0.0);
    EXPECT_EQ(state(1000.2, Vec2{dp, -dp}).second, 1000.0);
    const auto f3 = tankField<3>(0b100, 0.2);
    const auto s3 = stencil<3>();
    EXPECT_EQ(keptCount(f3, s3, Vec3{0.11, 0.09, 0.5 * dp}), 30);
}

// In the corner of the floor and the left wall, a particle at (dp/2, dp/2) discards the offsets
// with a >= 0 and b >= 0: (1,0), (2,0), (0,1), (0,2), (1,1), (2,1), (1,2), 7 of the 20; it keeps
// 13. In 3-D, the edge of floor and left wall at (dp/2, y, dp/2): fluid side a >= 0 and c >= 0:
// c = 0: a in 0..2 with a^2 + b^2 <= 6: a = 0: b in -2..2 minus the centre (4), a = 1: 5,
// a = 2: b in -1..1 (3): 12; c = 1 (a^2 + b^2 <= 5): a = 0: 5, a = 1: 5, a = 2: 3: 13; c = 2
// (a^2 + b^2 <= 2): a = 0: 3, a = 1: 3: 6; discarded 31 of 80, kept 49. A corner (floor,
// left and front walls) at (dp/2, dp/2, dp/2) discards the offsets with a, b, c >= 0 and
// 0 < a^2 + b^2 + c^2 <= 6: (1,0,0) x3, (2,0,0) x3, (1,1,0) x3, (2,1,0) x6, (1,1,1) x1,
// (2,1,1) x3 = 19 ((2,2,0): 8 > 6.76); kept 80 - 19 = 61.
TEST(LustStencil, CornersKeepTheSolidSide) {
    const auto f = tankField<2>(0b11, 0.4);
    const auto s = stencil<2>();
    EXPECT_EQ(keptCount(f, s, Vec2{0.5 * dp, 0.5 * dp}), 13);
    const auto s3 = stencil<3>();
    const auto edge = tankField<3>(0b101, 0.2);
    EXPECT_EQ(keptCount(edge, s3, Vec3{0.5 * dp, 0.1 + 0.5 * dp, 0.5 * dp}), 49);
    const auto corner = tankField<3>(0b111, 0.2);
    EXPECT_EQ(keptCount(corner, s3, Vec3{0.5 * dp, 0.5 * dp, 0.5 * dp}), 61);
}

// The pair loop's fictitious sum equals a plain fluid sum over real particles put where the
// fictitious ones are, with their densities rho_i + drhoH, masses rho_k dp^2 and Takeda
// velocities -(d_k/d_i) v_i: for particle i the two sums have the same terms in the same
// kernel, so they agree to the rounding of the distance grid, which is stored as float
// (relative 6e-8 on d_k and d_i, so on the Takeda velocities): 1e-7 relative. Particle i sits dp/2 above the
// floor in a hydrostatic block and moves (0.1, -0.05) m/s, so the pressure, the viscosity and
// the continuity terms are all exercised.
void checkAgainstRealParticles(ViscosityType vt) {
    const auto prm = params<2>();
    const TaitEquationOfState eos{rho0, gammaEos, B, c0};
    const Real H = 12 * dp;
    auto hydro = [&](Real y) { return rho0 * std::pow(1 + rho0 * 9.81 * (H - y) / B, 1 / gammaEos); };
    const int nx = 21;
    const Vec2 vi{0.1, -0.05};
    const std::size_t iCol = 10;
    ParticleSet<2> lust, real;
    std::vector<Vec2> wx;
    BoundaryParticleData<2> wd;
    for (int r = -3; r < 0; ++r)   // floor: three layers
        for (int a = -3; a < nx + 3; ++a) {
            wd.id.push_back(std::int64_t(wx.size()));
            wd.normal.push_back(Vec2{0, 1});
            wd.distance.push_back(-(r + 0.5) * dp);
            wx.push_back(Vec2{(a + 0.5) * dp, (r + 0.5) * dp});
        }
    for (std::size_t w = 0; w < wx.size(); ++w)
        lust.push_back(wx[w], Vec2{0, 0}, rho0, rho0 * dp * dp, prm.h, ParticleType::wall, std::int64_t(w));
    std::int64_t id = 1000;
    for (int r = 0; r < 12; ++r)
        for (int a = 0; a < nx; ++a) {
            const Vec2 x{(a + 0.5) * dp, (r + 0.5) * dp};
            const Real rho = hydro(x[1]);
            const Vec2 v = (r == 0 && a == int(iCol)) ? vi : Vec2{0, 0};
            lust.push_back(x, v, rho, rho * dp * dp, prm.h, ParticleType::fluid, id);
            real.push_back(x, v, rho, rho * dp * dp, prm.h, ParticleType::fluid, id);
            ++id;
        }
    // the real stand-ins for i's fictitious particles: rows b = -1, -2 under i
    const Vec2 xi{(iCol + 0.5) * dp, 0.5 * dp};
    const Real rhoi = hydro(xi[1]);
    const auto st = makeLustStencil<2>(dp, 2.6 * dp, false);
    int stand = 0;
    for (std::size_t q = 0; q < st.offset.size(); ++q) {
        const Vec2 xk = xi + st.offset[q];
        if (xk[1] >= 0) continue;
        // p_k = p_i + rho_i g depth, rho_k = the exact Tait density of p_k (the loop's series: 1e-9 rho_i)
        const Real rhok = eos.density(eos.pressure(rhoi) + rhoi * 9.81 * (-st.offset[q][1]));
        const Real ratio = (-xk[1]) / xi[1];   // d_k / d_i
        real.push_back(xk, -ratio * vi, rhok, rhok * dp * dp, prm.h, ParticleType::fluid, id++);
        ++stand;
    }
    ASSERT_EQ(stand, 8);

    Schemes sch;
    sch.densityDiffusion = DensityDiffusionType::none;
    ViscositySettings v;
    v.type = vt;
    auto run = [&](ParticleSet<2>& P, BoundaryType bt, LustBoundary<2>* lb, std::size_t& idx) {
        Vec2 lo{-4 * dp, -4 * dp}, hi{(nx + 4) * dp, 14 * dp};
        CellGrid<2> grid;
        grid.setup(lo, hi, 2.6 * dp * 1.05, 1);
        std::vector<std::uint32_t> perm;
        grid.sort(P.x, perm);
        ParticleSet<2> S = P;
        for (std::size_t k = 0; k < perm.size(); ++k) {
            S.x[k] = P.x[perm[k]], S.v[k] = P.v[perm[k]], S.rho[k] = P.rho[perm[k]];
            S.mass[k] = P.mass[perm[k]], S.type[k] = P.type[perm[k]], S.id[k] = P.id[perm[k]];
        }
        P = S;
        std::vector<Real> p(P.size()), c(P.size());
        for (std::size_t k = 0; k < P.size(); ++k) p[k] = eos.pressure(P.rho[k]), c[k] = eos.soundSpeed(P.rho[k]);
        for (std::size_t k = 0; k < P.size(); ++k)
            if (P.id[k] == 1000 + std::int64_t(iCol)) idx = k;
        sch.boundary = bt;
        auto model = makeForceModel<2>(sch, v, prm);
        ForceResult<2> out;
        const LustInput<2>* in = nullptr;
        if (lb) {
            lb->build(P, wd, dp, model->support(), prm, lo, hi);
            in = &lb->input(P.size());
        }
        model->evaluate(ForceInput<2>{P, p, c, grid, prm, in}, out);
        return out;
    };
    LustBoundary<2> lb;
    std::size_t il = 0, ir = 0;
    const auto a = run(lust, BoundaryType::lust, &lb, il);
    const auto b = run(real, BoundaryType::dbc, nullptr, ir);
    ASSERT_NEAR(lust.x[il][0], xi[0], 1e-12);
    const Real scale = 1e-7 * (norm(a.acc[il]) + 10);
    EXPECT_NEAR(a.acc[il][0], b.acc[ir][0], scale);
    EXPECT_NEAR(a.acc[il][1], b.acc[ir][1], scale);
    EXPECT_NEAR(a.drho[il], b.drho[ir], 1e-7 * (std::fabs(b.drho[ir]) + 1));
    EXPECT_GT(std::fabs(a.drho[il]), 1.0);   // the moving particle does compress (not a vacuous check)
    // the wall share of i's acceleration is reported, and the wall particles stay inert
    EXPECT_GT(norm(lb.wallAcceleration()[il]), 1.0);
    for (std::size_t k = 0; k < lust.size(); ++k)
        if (lust.type[k] != 0) {
            EXPECT_EQ(norm(a.acc[k]), 0);
            EXPECT_EQ(a.drho[k], 0);
        }
}

// Wall force (item 5 of issue 4): the fluid-fluid pair forces cancel in pairs, so the force of
// the fluid on the walls, -sum_i m_i a_i^wall, equals M g - sum_i m_i a_i exactly (round-off of
// the largest term); every fluid particle's share goes to one wall particle. A hydrostatic block
// in a 2-D box corner (floor and left wall), moving with random velocities.
TEST(LustWallForce, MomentumBalance) {
    const auto prm = params<2>();
    const TaitEquationOfState eos{rho0, gammaEos, B, c0};
    std::vector<Vec2> wx;
    BoundaryParticleData<2> wd;
    tankWalls<2>(0b11, 0.3, wx, wd);
    ParticleSet<2> raw;
    for (std::size_t w = 0; w < wx.size(); ++w)
        raw.push_back(wx[w], Vec2{0, 0}, rho0, rho0 * dp * dp, prm.h, ParticleType::wall, wd.id[w]);
    const Real H = 10 * dp;
    std::int64_t id = 100000;
    unsigned seed = 5;
    auto noise = [&] { seed = seed * 1664525u + 1013904223u; return (seed >> 8) / Real(1 << 24) - 0.5; };
    for (int r = 0; r < 10; ++r)
        for (int a = 0; a < 12; ++a) {
            const Vec2 x{(a + 0.5) * dp, (r + 0.5) * dp};
            const Real rho = rho0 * std::pow(1 + rho0 * 9.81 * (H - x[1]) / B, 1 / gammaEos);
            raw.push_back(x, Vec2{0.2 * noise(), 0.2 * noise()}, rho, rho * dp * dp, prm.h, ParticleType::fluid, id++);
        }
    const Vec2 lo{-4 * dp, -4 * dp}, hi{0.3 + dp, 0.3 + dp};
    CellGrid<2> grid;
    grid.setup(lo, hi, 2.6 * dp * 1.05, 1);
    std::vector<std::uint32_t> perm;
    grid.sort(raw.x, perm);
    ParticleSet<2> P = raw;
    for (std::size_t k = 0; k < perm.size(); ++k) {
        P.x[k] = raw.x[perm[k]], P.v[k] = raw.v[perm[k]], P.rho[k] = raw.rho[perm[k]];
        P.mass[k] = raw.mass[perm[k]], P.type[k] = raw.type[perm[k]], P.id[k] = raw.id[perm[k]];
    }
    std::vector<Real> p(P.size()), c(P.size());
    for (std::size_t k = 0; k < P.size(); ++k) p[k] = eos.pressure(P.rho[k]), c[k] = eos.soundSpeed(P.rho[k]);
    Schemes sch;
    sch.boundary = BoundaryType::lust;
    ViscositySettings v;
    auto model = makeForceModel<2>(sch, v, prm);
    LustBoundary<2> lb;
    lb.build(P, wd, dp, model->support(), prm, lo, hi);
    ForceResult<2> out;
    model->evaluate(ForceInput<2>{P, p, c, grid, prm, &lb.input(P.size())}, out);
    const auto f = lb.wallParticleForces(P, grid);
    ASSERT_EQ(f.size(), wx.size());
    Vec2 wall = Vec2::zero(), expected = Vec2::zero();
    Real scale = 0;
    int loaded = 0;
    for (const auto& fw : f) wall += fw, loaded += norm2(fw) > 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.type[i] != 0) continue;
        expected += P.mass[i] * (prm.gravity - out.acc[i]);
        scale = std::max(scale, P.mass[i] * norm(out.acc[i] - prm.gravity));
    }
    EXPECT_NEAR(wall[0], expected[0], 1e-10 * scale * P.size());
    EXPECT_NEAR(wall[1], expected[1], 1e-10 * scale * P.size());
    EXPECT_LT(wall[1], 0);        // the floor is pushed down
    EXPECT_LT(wall[0], 0);        // the left wall is pushed left
    EXPECT_GT(loaded, 12);        // shared out along both walls, not lumped on one particle
}

// The distance grid's node values against a brute-force build of the same rule (every surface
// point tested for every node: the nearest valid one within reach, ties to the lower index, the
// fluid-side filter by testing every wall particle): the bucketed ring search with its early stop
// gives the same float at every node, so every interpolated phi and every LUST result is
// unchanged by it. A 3-D box corner on the lattice (many exact ties: the layers share surface
// points) and the same walls with positions and distances jittered by up to 0.1 dp (no ties,
// nearest points in every direction).
template <int D>
void expectFieldEqualsBruteForce(const std::vector<Vec<D>>& x, const BoundaryParticleData<D>& data, Real L) {
    Vec<D> lo, hi;
    for (int k = 0; k < D; ++k) lo[k] = -4 * dp, hi[k] = L + dp;
    const Real cell = 0.5 * dp, reach = 2 * 2.6 * dp + dp, probe = 0.5 * dp;
    WallDistanceField<D> f;
    f.build(x, data.normal, data.distance, lo, hi, cell, reach, probe);
    const std::size_t nw = x.size();
    std::vector<Vec<D>> s(nw);
    std::vector<char> valid(nw, 1);
    for (std::size_t w = 0; w < nw; ++w) s[w] = x[w] + data.distance[w] * data.normal[w];
    for (std::size_t w = 0; w < nw; ++w) {
        const Vec<D> q = s[w] + probe * data.normal[w];
        for (std::size_t u = 0; u < nw; ++u)
            if (norm2(x[u] - q) < 0.25 * probe * 0.25 * probe) valid[w] = 0;
    }
    const int* n = f.nodesPerAxis();
    int idx[D];
    for (int k = 0; k < D; ++k) idx[k] = 0;
    std::size_t nodes = 0, negative = 0, capped = 0;
    for (;;) {
        Vec<D> p;
        for (int k = 0; k < D; ++k) p[k] = lo[k] + Real(idx[k]) * cell;
        Real best = reach * reach;
        std::int64_t bw = -1;
        for (std::size_t w = 0; w < nw; ++w) {
            if (!valid[w]) continue;
            const Real d2 = norm2(p - s[w]);
            if (d2 < best || (d2 == best && bw >= 0 && std::int64_t(w) < bw)) best = d2, bw = std::int64_t(w);
        }
        const float ref = bw < 0 ? float(reach) : float(std::clamp(dot(p - s[bw], data.normal[bw]), -reach, reach));
        ASSERT_EQ(f.node(idx), ref) << "node " << nodes;
        ++nodes;
        negative += ref < 0;
        capped += bw < 0;
        int k = 0;
        while (k < D && ++idx[k] >= n[k]) idx[k++] = 0;
        if (k == D) break;
    }
    EXPECT_GT(negative, nodes / 10);   // not vacuous: solid, fluid and capped nodes all present
    EXPECT_GT(capped, 0u);
    EXPECT_GT(nodes - negative - capped, nodes / 10);
}

TEST(LustField, BuildEqualsBruteForce) {
    {
        std::vector<Vec3> x;
        BoundaryParticleData<3> data;
        tankWalls<3>(0b111, 0.24, x, data);
        expectFieldEqualsBruteForce<3>(x, data, 0.24);
        std::uint64_t state = 12345;
        auto jitter = [&]() {   // uniform in [-0.1 dp, 0.1 dp]
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            return (Real((state >> 11) & ((1ull << 53) - 1)) / Real(1ull << 53) - 0.5) * 0.2 * dp;
        };
        for (std::size_t w = 0; w < x.size(); ++w) {
            for (int k = 0; k < 3; ++k) x[w][k] += jitter();
            data.distance[w] += jitter();
        }
        expectFieldEqualsBruteForce<3>(x, data, 0.24);
    }
    std::vector<Vec2> x;
    BoundaryParticleData<2> data;
    tankWalls<2>(0b11, 0.4, x, data);
    expectFieldEqualsBruteForce<2>(x, data, 0.4);
}

// The kept-offset table (boundary/LustKeptStencil.h) gives addLustFictitious the same sums to
// the bit as the direct selection (every stencil point tested against the support, then
// interpolated): the same points, with the same phi, in the same order. 3-D box corner, 400
// particles at random positions from inside the walls (-0.5 dp) to beyond the near-wall band
// (4 dp), random velocities and densities.
TEST(LustKept, TableEqualsDirectSelection) {
    const Real L = 0.2;
    const auto f = tankField<3>(0b111, L);
    const auto s = stencil<3>();
    LustInput<3> direct = input(f, s);
    direct.volume = dp * dp * dp;
    direct.nearWall = 2.6 * dp;
    direct.dMin = 0.25 * dp;
    Vec3 lo, hi;
    for (int k = 0; k < 3; ++k) lo[k] = -4 * dp, hi[k] = L + dp;
    LustKeptStencil<3> table;
    table.build(f, s, direct.anchor, dp, lo, hi, direct.nearWall);
    LustInput<3> tabled = direct;
    tabled.kept = &table;
    Vec3 out[1];
    direct.wallAcc = tabled.wallAcc = out;
    const auto prm = params<3>();
    const TaitEquationOfState eos{rho0, gammaEos, B, c0};
    const WendlandC2<3> kernel(prm.h);
    const ArtificialViscosity visc{prm.alpha, prm.h};
    std::uint64_t state = 777;
    auto uniform = [&](Real a, Real b) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return a + (b - a) * Real((state >> 11) & ((1ull << 53) - 1)) / Real(1ull << 53);
    };
    int listed = 0, withTerms = 0;
    for (int t = 0; t < 400; ++t) {
        const Vec3 xi{uniform(-0.5, 4) * dp, uniform(-0.5, 4) * dp, uniform(-0.5, 4) * dp};
        const Vec3 vi{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
        const Real rhoi = uniform(995, 1010), pi = eos.pressure(rhoi), ci = eos.soundSpeed(rhoi);
        Vec3 a1 = Vec3::zero(), a2 = Vec3::zero();
        Real dr1 = 0, dr2 = 0, mu1 = 0, mu2 = 0;
        addLustFictitious<3>(direct, 0, kernel, visc, eos, prm.eta2, prm.h, xi, vi, rhoi, pi, ci, a1, dr1, mu1);
        addLustFictitious<3>(tabled, 0, kernel, visc, eos, prm.eta2, prm.h, xi, vi, rhoi, pi, ci, a2, dr2, mu2);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(a1[k], a2[k]) << t;
        EXPECT_EQ(dr1, dr2) << t;
        EXPECT_EQ(mu1, mu2) << t;
        Real m[3];
        lustCentre(direct, xi, m);
        listed += table.find(m).mask != nullptr;
        withTerms += norm(a1) > 0;
    }
    EXPECT_GT(listed, 390);      // the table path is the one compared (the band reaches 2.6 dp + dp)
    EXPECT_GT(withTerms, 200);   // and most particles have fictitious terms
    EXPECT_LT(table.listedCount(), table.nodeCount());
    EXPECT_GT(table.listedCount(), 0u);
}

TEST(LustPairLoop, FictitiousSumEqualsRealParticlesArtificial) { checkAgainstRealParticles(ViscosityType::artificial); }
TEST(LustPairLoop, FictitiousSumEqualsRealParticlesLaminar) { checkAgainstRealParticles(ViscosityType::laminar); }

} // namespace
