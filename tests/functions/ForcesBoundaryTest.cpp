// forces with LUST and INTEGRAL walls (functions/ForcesLust.h, ForcesIntegral.h): the function
// object recomputes from the sampled particles what the solver's wall treatment does at that
// state, so runtime and offline sampling agree.
//  - LUST: the pressure + viscous wall force equals the solver's own (FluidSolver::
//    lustWallParticleForces after a force evaluation at the same state) to round-off, for
//    moving water; the pressure part alone equals the solver's force with the viscosity
//    switched off (alpha = 0), so the split is the solver's two terms, not an estimate.
//  - INTEGRAL: the per-element wall pressure equals the solver's boundary pass at the same
//    state; for a hydrostatic lattice at rest the floor carries rho0 g H W and a side wall
//    rho0 g H^2 / 2, and there is no viscous force (free-slip walls).
#include "functions/ForcesIntegral.h"
#include "functions/ForcesLust.h"
#include "geometry/BoundaryElements.h"
#include "geometry/InitialParticles.h"
#include "integration/FluidSolver.h"
#include "io/BoundaryElementsFile.h"
#include "io/BoundaryParticlesFile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <unistd.h>

using namespace sph;
namespace fs = std::filesystem;

namespace {

template <int D>
struct Tank {
    PreProcessSettings pre;
    PhysicalProperties phys;
    Schemes schemes;
    geometry::InitialParticles<D> init;
    fs::path dir;
};

// 1 m wide box (2-D: 1 x 1; 3-D: 1 x 0.4 x 1) open at the top, water 0.5 m deep, at rest on the
// hydrostatic lattice.
template <int D>
Tank<D> makeTank(double dp, BoundaryType boundary, const std::string& tag) {
    Tank<D> t;
    t.phys.dimension = D;
    t.phys.rho0 = 1000;
    t.phys.gravity = {0, 0, 0};
    t.phys.gravity[D - 1] = -9.81;
    t.schemes.boundary = boundary;
    t.pre.dp = dp;
    WallSpec tank;
    tank.name = "tank";
    tank.kind = "box";
    tank.box.max = {1, 1, 1};
    if (D == 3) tank.box.max[1] = 0.4;
    tank.openFaces = D == 2 ? faceYMax : faceZMax;
    t.pre.walls.push_back(tank);
    FluidSpec water;
    water.name = "water";
    water.kind = "fillBelow";
    water.level = 0.5;
    t.pre.fluids.push_back(water);
    t.init = geometry::buildInitialParticles<D>(t.pre, t.phys, t.schemes);
    t.dir = fs::temp_directory_path() / ("sphForcesBoundary_" + tag + std::to_string(D) + "_" + std::to_string(::getpid()));
    fs::create_directories(t.dir / "constant");
    return t;
}

template <int D>
PhysicsParameters<D> parameters(const Tank<D>& t, double alpha) {
    PhysicsParameters<D> prm;
    prm.rho0 = t.init.rho0;
    prm.gamma = t.init.gamma;
    prm.B = t.init.B;
    prm.c0 = std::sqrt(t.init.B * t.init.gamma / t.init.rho0);   // as the function object
    prm.h = t.init.h;
    prm.eta2 = 0.01 * prm.h * prm.h;
    prm.alpha = alpha;
    prm.gravity = Vec<D>::zero();
    prm.gravity[D - 1] = -9.81;
    return prm;
}

template <int D>
FunctionContext context(const Tank<D>& t, double alpha) {
    FunctionContext c;
    c.caseDir = t.dir;
    c.dimension = D;
    c.kernel = t.schemes.kernel;
    c.hOverDp = t.schemes.hOverDp;
    c.rho0 = t.init.rho0;
    c.B = t.init.B;
    c.gamma = t.init.gamma;
    c.gravity = t.phys.gravity;
    c.dp = t.init.dp;
    c.hasDomain = true;
    for (int k = 0; k < D; ++k) {
        c.domainMin[k] = t.init.domain.min[k];
        c.domainMax[k] = t.init.domain.max[k];
    }
    c.viscosity.alpha = alpha;
    c.boundary = t.schemes.boundary;
    FunctionContext::WallPatch w;
    w.name = "tank";
    w.first = 0;
    w.count = static_cast<long long>(t.init.nWall);
    w.boxMax = {1, D == 3 ? 0.4 : 1, D == 3 ? 1 : 0};
    c.wallPatches.push_back(w);
    return c;
}

template <int D>
DomainBox<D> domain(const Tank<D>& t) {
    DomainBox<D> d;
    for (int k = 0; k < D; ++k) {
        d.lo[k] = t.init.domain.min[k];
        d.hi[k] = t.init.domain.max[k];
    }
    return d;
}

template <int D>
double weight(const ParticleSet<D>& P) {
    double m = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == 0) m += P.mass[i];
    return 9.81 * m;
}

// The solver's LUST wall force summed over every wall particle, after a force evaluation.
template <int D>
Vec<D> solverLustForce(const Tank<D>& t, const ParticleSet<D>& P, double alpha, ParticleSet<D>* evaluated = nullptr) {
    ViscositySettings visc;
    visc.alpha = alpha;
    FluidSolver<D> s(P, parameters(t, alpha), t.schemes, visc, domain(t), 0.2);
    s.setLustWalls(t.init.boundary, t.init.dp);
    s.prepareStep();
    Vec<D> f = Vec<D>::zero();
    for (const auto& w : s.lustWallParticleForces()) f += w;
    if (evaluated) *evaluated = s.particles();
    return f;
}

template <int D>
void checkLust(double dp) {
    Tank<D> t = makeTank<D>(dp, BoundaryType::lust, "lust");
    writeBoundaryParticles<D>(t.dir / "constant" / "boundaryParticles.h5", t.init.boundary);
    ParticleSet<D> P = t.init.particles;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == 0)
            for (int a = 0; a < D; ++a) P.v[i][a] = 0.3 * u(rng);
    const double W = weight(P);
    const double alpha = 0.1;
    ParticleSet<D> S;   // the state as the solver holds it (sorted by cell)
    const Vec<D> total = solverLustForce(t, P, alpha, &S);
    const Vec<D> pressureOnly = solverLustForce(t, P, 0.0);

    LustWallForces<D> lw(context(t, alpha));
    const FunctionContext ctx = context(t, alpha);
    const WallForces f = lw.sum(S, ctx.wallPatches, Vector3{0.5, 0, 0});
    for (int a = 0; a < D; ++a) {
        // the same pair terms added in another order: round-off of the sums
        EXPECT_NEAR(f.pressure[a] + f.viscous[a], total[a], 1e-9 * W) << "axis " << a;
        EXPECT_NEAR(f.pressure[a], pressureOnly[a], 1e-9 * W) << "axis " << a;
    }
    const double viscous = std::hypot(f.viscous[0], f.viscous[1], f.viscous[2]);
    EXPECT_GT(viscous, 1e-3 * W);   // the viscous part was exercised (printed below)
    EXPECT_LT(f.pressure[D - 1], -0.5 * W);
    std::printf("  %d-D LUST, moving water: vertical pressure %.6g N, |viscous| %.6g N, weight %.6g N\n", D,
                f.pressure[D - 1], viscous, W);

    // the same particles in another order give the same numbers to the bit (runtime and
    // offline store the particles in different orders)
    ParticleSet<D> R = S;
    std::vector<std::size_t> order(S.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = order.size() - 1 - k;
    for (std::size_t k = 0; k < order.size(); ++k) {
        R.x[k] = S.x[order[k]], R.v[k] = S.v[order[k]], R.rho[k] = S.rho[order[k]], R.mass[k] = S.mass[order[k]];
        R.h[k] = S.h[order[k]], R.type[k] = S.type[order[k]], R.id[k] = S.id[order[k]];
    }
    LustWallForces<D> lw2(context(t, alpha));
    const WallForces g = lw2.sum(R, ctx.wallPatches, Vector3{0.5, 0, 0});
    for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(g.pressure[a], f.pressure[a]);
        EXPECT_EQ(g.viscous[a], f.viscous[a]);
        EXPECT_EQ(g.pressureMoment[a], f.pressureMoment[a]);
    }

    // at rest: no viscous force at all (artificial viscosity acts on approaching pairs only)
    LustWallForces<D> rest(context(t, alpha));
    const WallForces r = rest.sum(t.init.particles, ctx.wallPatches, Vector3{0.5, 0, 0});
    for (int a = 0; a < 3; ++a) EXPECT_EQ(r.viscous[a], 0.0);
    fs::remove_all(t.dir);
}

template <int D>
void checkIntegral(double dp) {
    Tank<D> t = makeTank<D>(dp, BoundaryType::integral, "integral");
    const auto elements = geometry::buildBoxWallElements<D>(t.pre, "preProcessDict");
    writeBoundaryElements<D>(t.dir / "constant" / "boundaryElements", elements);
    const ParticleSet<D>& P = t.init.particles;
    const double W = weight(P);
    ViscositySettings visc;
    visc.alpha = 0.01;
    FluidSolver<D> s(P, parameters(t, 0.01), t.schemes, visc, domain(t), 0.2);
    s.setIntegralWalls(elements, t.schemes, visc, 10, t.init.dp);
    s.prepareStep();

    const FunctionContext ctx = context(t, 0.01);
    IntegralWallForces<D> iw(ctx);
    const WallForces whole = iw.sum(s.particles(), ctx.wallPatches, Vector3{0.5, 0, 0});
    const auto& pS = iw.elementPressure();
    const auto& pSolver = s.integral()->elementPressure();
    ASSERT_EQ(pS.size(), pSolver.size());
    double pMax = 0, dMax = 0;
    for (std::size_t e = 0; e < pS.size(); ++e) {
        pMax = std::max(pMax, pSolver[e]);
        dMax = std::max(dMax, std::fabs(pS[e] - pSolver[e]));
    }
    // the same Shepard sums over the same neighbours in another order: round-off
    EXPECT_LT(dMax, 1e-12 * pMax);
    EXPECT_GT(pMax, 0.9 * 1000 * 9.81 * 0.5);

    // hydrostatic lattice: p_j = rho0 g (H - z_j) and the Shepard extrapolation with the
    // hydrostatic term rho_j g (z_j - z_s) is exact for it up to (rho_j/rho0 - 1) g (z_j - z_s)
    // (rho_j/rho0 - 1 < 1e-3 at 0.5 m with c0 = 10 sqrt(g H)): the floor carries rho0 g H W
    // (H = 0.5, W = 1, 3-D: times the depth 0.4) within 0.2 %. On the left wall the elements
    // fully under water are exact under the midpoint rule for a linear p; the row that the free
    // surface cuts misses at most rho0 g dp^2 / 8 per unit width, dp^2 / (4 H^2) of the thrust
    // rho0 g H^2 / 2 (0.04 % at dp 0.02, 1 % at dp 0.1): tolerance 0.2 % plus that.
    FunctionContext one = ctx;
    one.wallPatches[0].faceAxis = D - 1;   // tank.bottom
    const WallForces floor = iw.sum(s.particles(), one.wallPatches, Vector3{0.5, 0, 0});
    one.wallPatches[0].faceAxis = 0;   // tank.left
    const WallForces left = iw.sum(s.particles(), one.wallPatches, Vector3{0, 0, 0});
    const double H = 0.5, depth = D == 3 ? 0.4 : 1, rgH = 1000 * 9.81 * H * depth;
    EXPECT_NEAR(floor.pressure[D - 1], -rgH * 1.0, 2e-3 * rgH);
    EXPECT_NEAR(floor.pressure[0], 0.0, 1e-12 * rgH);
    const double surfaceRow = dp * dp / (4 * H * H);
    EXPECT_NEAR(left.pressure[0], -0.5 * rgH * H, (2e-3 + surfaceRow) * 0.5 * rgH * H);
    EXPECT_NEAR(left.pressure[D - 1], 0.0, 1e-12 * rgH);   // normal forces only on a vertical wall
    if (D == 2) {
        // moment of the left wall about its foot: the thrust acts at H/3 above the floor,
        // M_z = x F_y - y F_x = -(H/3) F_x
        EXPECT_NEAR(left.pressureMoment[2], -H / 3 * left.pressure[0], 5e-3 * std::fabs(H / 3 * left.pressure[0]));
    }
    for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(whole.viscous[a], 0.0);   // free-slip INTEGRAL walls: no wall shear
        EXPECT_EQ(whole.viscousMoment[a], 0.0);
    }
    // symmetric tank: the side walls' thrusts cancel
    EXPECT_NEAR(whole.pressure[0], 0.0, 1e-9 * W);
    std::printf("  %d-D INTEGRAL, lattice at rest: floor %.6g N (rho0 g H A = %.6g), left %.6g N (rho0 g H^2/2 = %.6g), "
                "whole %.6g N, weight %.6g N\n",
                D, floor.pressure[D - 1], -rgH, left.pressure[0], -0.5 * rgH * H, whole.pressure[D - 1], W);
    fs::remove_all(t.dir);
}

} // namespace

TEST(ForcesLust, PressureAndViscousPartsAreTheSolversWallForce2D) { checkLust<2>(0.05); }
TEST(ForcesLust, PressureAndViscousPartsAreTheSolversWallForce3D) { checkLust<3>(0.05); }
TEST(ForcesIntegral, WallPressureIsTheSolversAndHydrostatic2D) { checkIntegral<2>(0.02); }
TEST(ForcesIntegral, WallPressureIsTheSolversAndHydrostatic3D) { checkIntegral<3>(0.1); }
