// forces: the force on the walls is exactly what the solver's momentum equation says the
// walls do to the fluid (M g minus the fluid's total momentum rate, fluid-fluid pairs cancel),
// for moving water; and water at rest in a symmetric tank pushes with no net horizontal force
// or moment.
#include "functions/Forces.h"
#include "functions/SampleInput.h"
#include "geometry/InitialParticles.h"
#include "neighbours/CellGrid.h"
#include "physics/ForceModel.h"
#include "physics/TaitEquationOfState.h"

#include <random>

#include <gtest/gtest.h>

#include <cmath>

using namespace sph;

namespace {

template <int D>
void checkTankAtRest(double dp) {
    PhysicalProperties phys;
    phys.dimension = D;
    phys.rho0 = 1000;
    phys.gravity = {0, 0, 0};
    phys.gravity[D - 1] = -9.81;
    Schemes schemes;
    PreProcessSettings pre;
    pre.dp = dp;
    WallSpec tank;
    tank.name = "tank";
    tank.kind = "box";
    tank.box.max = {1, 1, 1};
    if (D == 3) tank.box.max[1] = 0.4;
    tank.openFaces = D == 2 ? faceYMax : faceZMax;
    pre.walls.push_back(tank);
    FluidSpec water;
    water.name = "water";
    water.kind = "fillBelow";
    water.level = 0.5;
    pre.fluids.push_back(water);
    const auto init = geometry::buildInitialParticles<D>(pre, phys, schemes);

    FunctionContext ctx;
    ctx.dimension = D;
    ctx.rho0 = init.rho0;
    ctx.B = init.B;
    ctx.gamma = init.gamma;
    ctx.gravity = phys.gravity;
    ctx.dp = dp;
    ctx.wallPatches.push_back({"tank", 0, static_cast<long long>(init.nWall)});
    SampleInput<D> in(init.particles, ctx);
    Vector3 cofr{0.5, 0, 0};
    if (D == 3) cofr[1] = 0.2;
    const WallForces f = wallForces<D>(in, ctx.wallPatches, cofr);

    double fluidMass = 0;
    for (std::size_t i = 0; i < init.particles.size(); ++i)
        if (init.particles.type[i] == 0) fluidMass += init.particles.mass[i];
    const double weight = fluidMass * 9.81;
    // At rest there is no viscous force (artificial viscosity acts on approaching pairs only).
    for (int a = 0; a < 3; ++a) EXPECT_EQ(f.viscous[a], 0.0);
    // The tank and the water are mirror-symmetric about x = 0.5: no horizontal force and no
    // moment about the centre line, to round-off.
    EXPECT_LT(std::fabs(f.pressure[0]), 1e-9 * weight);
    if (D == 2) {
        EXPECT_LT(std::fabs(f.pressureMoment[2]), 1e-9 * weight);
    }
    // The lattice start carries most of the weight: not exactly all, because it is not in
    // exact discrete equilibrium (printed; the settled tank is checked by a case test).
    const double vertical = f.pressure[D - 1] + f.viscous[D - 1];
    EXPECT_LT(vertical, 0.0);
    std::printf("  %d-D tank at rest, dp %g: wall force %.6g N, fluid weight %.6g N (%.3f %%)\n", D, dp, vertical,
                -weight, 100 * (vertical + weight) / weight);

    // Moving water: random velocities, so the viscous term acts too. The solver's pair loop
    // gives every particle's acceleration; summed over the fluid, sum m_i a_i = M g + (force of
    // the walls on the fluid), so the force on the walls is M g - sum m_i a_i, exactly.
    ParticleSet<D> P = init.particles;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == 0)
            for (int a = 0; a < D; ++a) P.v[i][a] = 0.3 * u(rng);
    PhysicsParameters<D> prm;
    prm.rho0 = init.rho0;
    prm.gamma = init.gamma;
    prm.B = init.B;
    prm.c0 = init.c0;
    prm.h = init.h;
    prm.eta2 = 0.01 * prm.h * prm.h;
    prm.alpha = 0.01;
    prm.delta = 0.1;
    for (int a = 0; a < D; ++a) prm.gravity[a] = phys.gravity[a];
    CellGrid<D> grid;
    Vec<D> lo, hi;
    for (int a = 0; a < D; ++a) {
        lo[a] = init.domain.min[a];
        hi[a] = init.domain.max[a];
    }
    grid.setup(lo, hi, 1.05 * init.supportRadius, 2);
    std::vector<std::uint32_t> perm;
    grid.sort(P.x, perm);
    ParticleSet<D> S = P;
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
    ForceResult<D> r;
    makeForceModel<D>(schemes, visc, prm)->evaluate(ForceInput<D>{S, p, c, grid, prm}, r);
    std::array<double, 3> expected{0, 0, 0};
    for (std::size_t k = 0; k < S.size(); ++k)
        if (S.type[k] == 0)
            for (int a = 0; a < D; ++a) expected[a] += S.mass[k] * (prm.gravity[a] - r.acc[k][a]);
    ctx.viscosity = visc;
    SampleInput<D> moving(S, ctx);
    const WallForces fm = wallForces<D>(moving, ctx.wallPatches, cofr);
    double viscousNorm = 0;
    for (int a = 0; a < D; ++a) {
        // the same pair terms summed in another order: agreement to round-off of the sums
        EXPECT_NEAR(fm.pressure[a] + fm.viscous[a], expected[a], 1e-9 * weight) << "axis " << a;
        viscousNorm += fm.viscous[a] * fm.viscous[a];
    }
    EXPECT_GT(viscousNorm, 0.0);  // the viscous part was exercised
}

} // namespace

TEST(Forces, WallForceIsTheMomentumBalance2D) { checkTankAtRest<2>(0.02); }
TEST(Forces, WallForceIsTheMomentumBalance3D) { checkTankAtRest<3>(0.05); }
