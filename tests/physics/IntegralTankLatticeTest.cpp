// The INTEGRAL pair loop's two pressure forms (physics/IntegralPressureForm.h) on the initial
// hydrostatic lattice of issue 4's 3-D tank (tests/cases/data/tank3D: water 0.2 m deep in a
// 0.2 x 0.2 m box, dp 0.02, h/dp 1.5; docs/boundary-conditions.md "Hydrostatic tank, 3-D"):
// one force evaluation, the mean vertical acceleration of each row over g (0: in balance) and
// the mean sideways acceleration towards the nearest side wall, split into interior (farther
// than 2h from both side walls), face (within 2h of one) and edge (within 2h of two) particles.
#include "boundary/IntegralBoundary.h"
#include "core/Settings.h"
#include "geometry/BoundaryElements.h"
#include "kernels/WendlandC2.h"
#include "physics/ForceModelIntegral.h"
#include "physics/TaitEquationOfState.h"
#include "support/SortedScene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace sph;

namespace {

struct RowBalance {
    // per row (iz) and class (0 interior, 1 face, 2 edge): mean a_z / g and the mean sideways
    // acceleration towards the nearest side wall over g; worst over rows and classes.
    Real az[10][3] = {}, side[10][3] = {};
    int count[10][3] = {};
    Real worstAz = 0, worstSide = 0;
};

RowBalance tankLattice(Real hOverDp, IntegralPressureForm form) {
    const Real dp = 0.02, H = 0.2, L = 0.2, g = 9.81, rho0 = 1000;
    PhysicsParameters<3> prm;
    prm.rho0 = rho0;
    prm.gamma = 7;
    prm.c0 = 10 * std::sqrt(g * H);   // coefSound 10 (tank3D's physicalProperties)
    prm.B = prm.c0 * prm.c0 * rho0 / prm.gamma;
    prm.gravity = Vec3{0, 0, -g};
    prm.h = hOverDp * dp;
    prm.eta2 = 0.01 * prm.h * prm.h;
    prm.alpha = 0.01;
    const TaitEquationOfState eos{prm.rho0, prm.gamma, prm.B, prm.c0};
    // the case's elements (sphPreProcess: the box's inner faces, open top)
    BoundaryElementSet<3> e;
    geometry::appendBoxTankElements<3>("tank", Vec3{0, 0, 0}, Vec3{L, L, 0.3}, faceZMax, dp, e);
    ParticleSet<3> P;
    const int n = 10;
    std::int64_t id = 0;
    for (int iz = 0; iz < n; ++iz)
        for (int iy = 0; iy < n; ++iy)
            for (int ix = 0; ix < n; ++ix) {
                const Vec3 x{(ix + 0.5) * dp, (iy + 0.5) * dp, (iz + 0.5) * dp};
                const Real rho = eos.density(rho0 * g * (H - x[2]));
                P.push_back(x, Vec3{0, 0, 0}, rho, rho * dp * dp * dp, prm.h, ParticleType::fluid, id++);
            }
    // the wall particles (inert under INTEGRAL): the lattice points outside the box within
    // nLayers = ceil(R/dp) of it, up to the box's top (sphPreProcess, geometry/InitialParticles.h)
    const int nL = int(std::ceil(2 * hOverDp - 1e-9)), nTop = int(std::lround(0.3 / dp));
    for (int iz = -nL; iz < nTop; ++iz)
        for (int iy = -nL; iy < n + nL; ++iy)
            for (int ix = -nL; ix < n + nL; ++ix) {
                if (iz >= 0 && iy >= 0 && iy < n && ix >= 0 && ix < n) continue;   // inside the box
                const Vec3 x{(ix + 0.5) * dp, (iy + 0.5) * dp, (iz + 0.5) * dp};
                P.push_back(x, Vec3{0, 0, 0}, rho0, rho0 * dp * dp * dp, prm.h, ParticleType::wall, id++);
            }
    const Vec3 lo{-0.1, -0.1, -0.1}, hi{0.3, 0.3, 0.4};
    Schemes s;
    s.boundary = BoundaryType::integral;
    s.densityDiffusion = DensityDiffusionType::none;
    ViscositySettings vs;
    IntegralBoundary<3> boundary(e, lo, hi);
    boundary.setSafetyDistance(dp / 4);   // as sphFoam
    const auto model = makeIntegralForceModel<3>(s, vs, prm, &boundary, form);
    CellGrid<3> grid;
    grid.setup(lo, hi, model->support() * Real(1.05), 2);
    const ParticleSet<3> Q = sph::testing::sortedByCell(grid, P);
    std::vector<Real> p, c;
    sph::testing::pressureAndSoundSpeed(Q, eos, p, c);
    ForceResult<3> out;
    model->evaluate(ForceInput<3>{Q, p, c, grid, prm, nullptr}, out);

    RowBalance r;
    const Real band = 2 * prm.h;
    {   // the wall lattice's defect d_i = -(G^w_i + grad gamma_i) relative to |grad gamma_i|, per row
        const WendlandC2<3> W(prm.h);
        Real rel[10] = {}, gmag[10] = {};
        for (std::size_t i = 0; i < Q.size(); ++i) {
            if (Q.type[i] != std::uint8_t(ParticleType::fluid)) continue;
            const Vec3 gg = boundary.gradGamma()[i];
            if (!(norm(gg) > 0)) continue;
            Vec3 gw = Vec3::zero();
            for (std::size_t j = 0; j < Q.size(); ++j) {
                if (Q.type[j] == std::uint8_t(ParticleType::fluid)) continue;
                const Vec3 xij = Q.x[i] - Q.x[j];
                const Real rr = norm(xij);
                if (rr < W.support()) gw += (Q.mass[j] / Q.rho[j] * W.F(rr)) * xij;
            }
            const int iz = std::clamp(int(Q.x[i][2] / dp), 0, n - 1);
            rel[iz] = std::max(rel[iz], norm(gw + gg) * prm.h);
            gmag[iz] = std::max(gmag[iz], norm(gg));
        }
        for (int iz = 0; iz < n; ++iz)
            std::printf("  row %d: max |grad gamma| %.3g 1/m, max h |G^w + grad gamma| %.4f\n", iz, double(gmag[iz]), double(rel[iz]));
    }
    for (std::size_t i = 0; i < Q.size(); ++i) {
        if (Q.type[i] != std::uint8_t(ParticleType::fluid)) continue;
        const Vec3 x = Q.x[i];
        const int iz = std::clamp(int(x[2] / dp), 0, n - 1);
        // distance to the nearest x wall and y wall, and the unit vector towards the nearest wall
        const Real dx = std::min(x[0], L - x[0]), dy = std::min(x[1], L - x[1]);
        const int cls = int(dx < band) + int(dy < band);
        Vec3 toWall{0, 0, 0};
        if (dx <= dy) toWall[0] = x[0] < L / 2 ? -1 : 1;
        else toWall[1] = x[1] < L / 2 ? -1 : 1;
        r.az[iz][cls] += out.acc[i][2] / g;
        r.side[iz][cls] += cls ? dot(out.acc[i], toWall) / g : 0;
        ++r.count[iz][cls];
    }
    for (int iz = 0; iz < n; ++iz)
        for (int k = 0; k < 3; ++k)
            if (r.count[iz][k]) {
                r.az[iz][k] /= r.count[iz][k];
                r.side[iz][k] /= r.count[iz][k];
                // the top 2h (rows above H - 2h) are the free surface's: not checked, as in the case test
                if ((iz + 0.5) * dp < H - band) {
                    r.worstAz = std::max(r.worstAz, std::fabs(r.az[iz][k]));
                    r.worstSide = std::max(r.worstSide, std::fabs(r.side[iz][k]));
                }
            }
    std::printf("tank3D lattice, h/dp %.2f, %s: row  a_z/g (interior face edge)   a_side/g (face edge)\n",
                double(hOverDp), form == IntegralPressureForm::symmetric ? "symmetric" : "wall lattice");
    for (int iz = 0; iz < n; ++iz)
        std::printf("  z %.3f  %+8.4f %+8.4f %+8.4f   %+8.4f %+8.4f\n", double((iz + 0.5) * dp), double(r.az[iz][0]),
                    double(r.az[iz][1]), double(r.az[iz][2]), double(r.side[iz][1]), double(r.side[iz][2]));
    std::printf("  worst below H - 2h: |a_z|/g %.4f, |a_side|/g %.4f\n", double(r.worstAz), double(r.worstSide));
    return r;
}

} // namespace

// Measured (worst over rows below H - 2h and the three classes, |a_z|/g and |a_side|/g):
// h/dp 1.5 symmetric 0.652 / 0.302, wall lattice 0.043 / 0.0049; h/dp 2 symmetric 0.369 / 0.131,
// wall lattice 0.023 / 0.0045 (docs/boundary-conditions.md "Hydrostatic tank, 3-D").
// Bounds: the symmetric form must show the lattice defect times the absolute pressure (above
// 0.25 g at both h/dp: 2 p/rho (G - grad gamma) with the 2.8-7.8 % defects of the docs); the
// wall-lattice form removes it for the uniform part of p and leaves the first-moment lattice
// error of the hydrostatic variation p_j - p_i ~ rho g |x_ij|, bounded by 0.1 g as in
// IntegralBoundary2D.HydrostaticLatticeAtRest (g times the lattice-vs-gamma discrepancy 3.1e-2
// with a safety factor 3); sideways the same bound halved (the measured 0.005 g is 10x below it).
// The free surface's rows far from the side walls (interior class, no wall in reach) are left
// exactly as the symmetric form has them.
TEST(IntegralTankLattice3D, PressureFormsOnTheInitialLattice) {
    for (Real hdp : {Real(1.5), Real(2)}) {
        const RowBalance sym = tankLattice(hdp, IntegralPressureForm::symmetric);
        const RowBalance wl = tankLattice(hdp, IntegralPressureForm::wallLattice);
        EXPECT_GT(sym.worstAz, 0.25);
        EXPECT_LT(wl.worstAz, 0.1);
        EXPECT_LT(wl.worstSide, 0.05);
        for (int iz = 8; iz < 10; ++iz) EXPECT_NEAR(wl.az[iz][0], sym.az[iz][0], 1e-12) << iz;
    }
}
