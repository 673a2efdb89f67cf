// forces on bodies (preProcessDict `bodies`, functions/Forces.cpp): `patches` names a body as
// well as a wall; under DBC the body particles are boundary particles like a wall's, so the
// force on tank + body is exactly what the solver's momentum equation says the boundary does to
// the fluid (M g minus the fluid's total momentum rate), and the body's share and the tank's
// add up to it. Under LUST and INTEGRAL the fluid has no pair with a body particle
// (physics/ForceEvaluation.h, ForceEvaluationIntegral.h), so a body there is an input error;
// so is a face of a body and an unknown name, whose message lists the walls and the bodies.
#include "core/InputError.h"
#include "functions/Forces.h"
#include "functions/SampleInput.h"
#include "geometry/InitialParticles.h"
#include "neighbours/CellGrid.h"
#include "physics/ForceModel.h"
#include "physics/TaitEquationOfState.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <unistd.h>

using namespace sph;

namespace {

struct BodyTank {
    PhysicalProperties phys;
    Schemes schemes;
    geometry::InitialParticles<2> init;
    FunctionContext ctx;
};

// The 1 x 1 m tank, water 0.8 m deep, a fixed 0.2 x 0.2 m body centred at (0.5, 0.4), dp 0.05.
BodyTank makeBodyTank() {
    BodyTank t;
    t.phys.dimension = 2;
    t.phys.rho0 = 1000;
    t.phys.gravity = {0, -9.81, 0};
    PreProcessSettings pre;
    pre.dp = 0.05;
    WallSpec tank;
    tank.name = "tank";
    tank.kind = "box";
    tank.box.max = {1, 1, 0};
    tank.openFaces = faceYMax;
    pre.walls.push_back(tank);
    FluidSpec water;
    water.name = "water";
    water.kind = "fillBelow";
    water.level = 0.8;
    pre.fluids.push_back(water);
    BodySpec body;
    body.name = "obstacle";
    body.kind = "box";
    body.box.min = {0.4, 0.3, 0};
    body.box.max = {0.6, 0.5, 0};
    body.motion = BodyMotion::fixed;
    body.density = 1000;
    pre.bodies.push_back(body);
    t.init = geometry::buildInitialParticles<2>(pre, t.phys, t.schemes);
    auto& c = t.ctx;
    c.dictFile = "case/system/controlDict";
    c.dimension = 2;
    c.rho0 = t.init.rho0;
    c.B = t.init.B;
    c.gamma = t.init.gamma;
    c.gravity = t.phys.gravity;
    c.dp = pre.dp;
    c.wallPatches.push_back({"tank", 0, static_cast<long long>(t.init.nWall)});
    c.bodyPatches.push_back({"obstacle", static_cast<long long>(t.init.nWall + t.init.nFluid),
                             static_cast<long long>(t.init.nBody)});
    return t;
}

FunctionObjectSpec forcesSpec(std::vector<std::string> patches) {
    FunctionObjectSpec s;
    s.name = "f";
    s.type = "forces";
    s.patches = std::move(patches);
    s.CofR = {0.5, 0.4, 0};
    s.line = 7;
    return s;
}

// Samples a forces function with these patches on S and returns its row.
WallForces sampleForces(const FunctionContext& ctx, std::vector<std::string> patches, const ParticleSet<2>& S) {
    Forces<2> f(forcesSpec(std::move(patches)), ctx);
    const auto dir = std::filesystem::temp_directory_path() / ("sphForcesBodyTest_" + std::to_string(::getpid()));
    f.open(dir);
    SampleInput<2> in(S, ctx);
    f.sample(0, in);
    f.close();
    std::filesystem::remove_all(dir);
    return f.last();
}

std::string inputErrorOf(const FunctionContext& ctx, std::vector<std::string> patches) {
    try {
        Forces<2> f(forcesSpec(std::move(patches)), ctx);
    } catch (const InputError& e) {
        EXPECT_EQ(e.key(), "functions.f.patches");
        EXPECT_EQ(e.line(), 7);
        return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return {};
}

} // namespace

TEST(ForcesBody, TankAndBodyCarryTheMomentumBalance2D) {
    BodyTank t = makeBodyTank();
    ASSERT_EQ(t.init.nBody, 16u);   // 0.2 x 0.2 m on the dp 0.05 lattice: 4 x 4 points
    const auto& init = t.init;
    // Moving water (random velocities: the viscous term acts too), sorted into cell order as the
    // solver holds it.
    ParticleSet<2> P = init.particles;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == 0)
            for (int a = 0; a < 2; ++a) P.v[i][a] = 0.3 * u(rng);
    PhysicsParameters<2> prm;
    prm.rho0 = init.rho0;
    prm.gamma = init.gamma;
    prm.B = init.B;
    prm.c0 = init.c0;
    prm.h = init.h;
    prm.eta2 = 0.01 * prm.h * prm.h;
    prm.alpha = 0.01;
    prm.delta = 0.1;
    for (int a = 0; a < 2; ++a) prm.gravity[a] = t.phys.gravity[a];
    CellGrid<2> grid;
    Vec<2> lo, hi;
    for (int a = 0; a < 2; ++a) {
        lo[a] = init.domain.min[a];
        hi[a] = init.domain.max[a];
    }
    grid.setup(lo, hi, 1.05 * init.supportRadius, 2);
    std::vector<std::uint32_t> perm;
    grid.sort(P.x, perm);
    ParticleSet<2> S = P;
    for (std::size_t k = 0; k < perm.size(); ++k) {
        S.x[k] = P.x[perm[k]];
        S.v[k] = P.v[perm[k]];
        S.rho[k] = P.rho[perm[k]];
        S.mass[k] = P.mass[perm[k]];
        S.type[k] = P.type[perm[k]];
        S.id[k] = P.id[perm[k]];
    }
    const TaitEquationOfState eos{prm.rho0, prm.gamma, prm.B, prm.c0};
    std::vector<Real> p(S.size()), c(S.size());
    for (std::size_t k = 0; k < S.size(); ++k) {
        p[k] = eos.pressure(S.rho[k]);
        c[k] = eos.soundSpeed(S.rho[k]);
    }
    ViscositySettings visc;
    visc.alpha = prm.alpha;
    ForceResult<2> r;
    makeForceModel<2>(t.schemes, visc, prm)->evaluate(ForceInput<2>{S, p, c, grid, prm}, r);
    // sum over the fluid of m_i a_i = M g + (force of the tank and the body on the fluid)
    std::array<double, 3> expected{0, 0, 0};
    double weight = 0;
    for (std::size_t k = 0; k < S.size(); ++k)
        if (S.type[k] == 0) {
            weight += S.mass[k] * 9.81;
            for (int a = 0; a < 2; ++a) expected[a] += S.mass[k] * (prm.gravity[a] - r.acc[k][a]);
        }
    t.ctx.viscosity = visc;
    const WallForces all = sampleForces(t.ctx, {"tank", "obstacle"}, S);
    const WallForces tank = sampleForces(t.ctx, {"tank"}, S);
    const WallForces body = sampleForces(t.ctx, {"obstacle"}, S);
    for (int a = 0; a < 2; ++a) {
        // the solver's pair terms summed in another order: agreement to round-off of the sums
        EXPECT_NEAR(all.pressure[a] + all.viscous[a], expected[a], 1e-9 * weight) << "axis " << a;
        EXPECT_NEAR(tank.pressure[a] + body.pressure[a], all.pressure[a], 1e-9 * weight) << "axis " << a;
        EXPECT_NEAR(tank.viscous[a] + body.viscous[a], all.viscous[a], 1e-9 * weight) << "axis " << a;
    }
    EXPECT_NEAR(tank.pressureMoment[2] + body.pressureMoment[2], all.pressureMoment[2], 1e-9 * weight);
    // Without the body's particles the balance fails by the body's share: the body is not
    // counted as part of the tank (ids of its own range).
    EXPECT_GT(std::fabs(body.pressure[1]), 0.01 * weight);
    EXPECT_GT(std::fabs(body.viscous[0]) + std::fabs(body.viscous[1]), 0.0);
}

TEST(ForcesBody, BodyAtRestIsBuoyedUp2D) {
    BodyTank t = makeBodyTank();
    const WallForces b = sampleForces(t.ctx, {"obstacle"}, t.init.particles);
    // The lattice start, hydrostatic density: the body, submerged 0.3 to 0.5 m below the
    // surface, is pushed up by about rho0 g V = 1000 * 9.81 * 0.04 = 392.4 N/m. At t = 0 the
    // fluid next to it is not in discrete equilibrium (the settled value is checked by the case
    // test physics_bodyForces2D_buoyancy); upwards, and within 10 % here (measured -3.4 %).
    const double buoyancy = 1000 * 9.81 * 0.04;
    std::printf("  body at rest, dp 0.05, t = 0: vertical force %.6g N/m, rho0 g V %.6g N/m\n", b.pressure[1], buoyancy);
    EXPECT_NEAR(b.pressure[1], buoyancy, 0.1 * buoyancy);
    // mirror-symmetric about x = 0.5: no horizontal force, no moment about the body's centre
    EXPECT_LT(std::fabs(b.pressure[0]), 1e-9 * buoyancy);
    EXPECT_LT(std::fabs(b.pressureMoment[2]), 1e-9 * buoyancy);
    for (int a = 0; a < 3; ++a) EXPECT_EQ(b.viscous[a], 0.0);   // at rest
}

TEST(ForcesBody, SelectionErrors) {
    BodyTank t = makeBodyTank();
    // an unknown name lists the walls and the bodies
    const std::string unknown = inputErrorOf(t.ctx, {"hull"});
    EXPECT_NE(unknown.find("walls: tank"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("bodies: obstacle"), std::string::npos) << unknown;
    // faces are for box walls
    const std::string face = inputErrorOf(t.ctx, {"obstacle.left"});
    EXPECT_NE(face.find("without a face"), std::string::npos) << face;
    // LUST and INTEGRAL: the fluid has no pair with a body particle; refused before any
    // constant/ file is read (the context names no case)
    for (BoundaryType b : {BoundaryType::lust, BoundaryType::integral}) {
        FunctionContext c = t.ctx;
        c.boundary = b;
        const std::string m = inputErrorOf(c, {"tank", "obstacle"});
        EXPECT_NE(m.find("boundary dbc only"), std::string::npos) << m;
        EXPECT_NE(m.find("case/system/controlDict"), std::string::npos) << m;
    }
}
