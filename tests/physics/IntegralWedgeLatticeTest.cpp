// The INTEGRAL pair loop's two pressure forms (physics/IntegralPressureForm.h) on the initial
// hydrostatic state of tutorials/stillWater/wedge2D (issue 4's wedge: 32-degree slopes, h/dp 1.3)
// at dp 0.02, built in memory as sphPreProcess builds it (geometry/InitialParticles.h, the
// elements as in utilities/sphPreProcess): one force evaluation, the largest spurious
// acceleration |a_i| (the state is at rest and hydrostatic: 0 in the continuum) per region, and
// what the wall-lattice guard w_i does there (docs/boundary-conditions.md "The wall-lattice form (I-9w) on the wedge").
#include "boundary/IntegralBoundary.h"
#include "core/Settings.h"
#include "geometry/BoundaryElements.h"
#include "geometry/CaseSurfaces.h"
#include "geometry/HiddenBoundaryElements.h"
#include "geometry/InitialParticles.h"
#include "io/CaseDictionaries.h"
#include "kernels/WendlandC2.h"
#include "physics/ForceModelIntegral.h"
#include "physics/TaitEquationOfState.h"
#include "support/SortedScene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace sph;

namespace {

// Regions of the fluid, by the nearest feature within 2h: 0 interior, 1 tank floor/side walls,
// 2 tank corners, 3 wedge slopes, 4 wedge apex, 5 wedge feet (slope meets floor), 6 free surface
// (top 2h, far from walls).
constexpr int kRegions = 7;
const char* regionName[kRegions] = {"interior", "tank walls", "tank corners", "slopes", "apex", "feet", "surface"};

Real segDist(const Vec<2>& x, const Vec<2>& a, const Vec<2>& b) {
    const Vec<2> ab = b - a;
    const Real t = std::clamp(dot(x - a, ab) / dot(ab, ab), Real(0), Real(1));
    return norm(x - (a + t * ab));
}

int region(const Vec<2>& x, Real band) {
    const Vec<2> apex{1.0, 0.25}, footL{0.6, 0}, footR{1.4, 0};
    if (norm(x - apex) < band) return 4;
    if (norm(x - footL) < band || norm(x - footR) < band) return 5;
    if (segDist(x, footL, apex) < band || segDist(x, footR, apex) < band) return 3;
    const bool nearFloor = x[1] < band, nearSide = x[0] < band || x[0] > 2 - band;
    if (nearFloor && nearSide) return 2;
    if (nearFloor || nearSide) return 1;
    if (x[1] > 0.6 - band) return 6;
    return 0;
}

struct WedgeResult {
    Real maxAcc[kRegions] = {};     // largest |a_i| / g
    Real meanAcc[kRegions] = {};    // mean |a_i| / g
    Real maxRel[kRegions] = {};     // largest |G^w_i + grad gamma_i| / |grad gamma_i|
    Real minW[kRegions] = {};       // smallest guard weight
    int count[kRegions] = {};
    Real worstWalls = 0;            // largest |a_i|/g over all regions but the free surface
    Real maxFull[kRegions] = {};    // largest |a_i|/g with the I-9w correction at w_i = 1 everywhere
    Real maxComplete[kRegions] = {};  // largest |G^f_i + G^w_i| / |grad gamma_i| (gamma_i < 0.99)
    int offByGuard[kRegions] = {};  // particles with gamma_i < 0.99 the guard does not weigh fully (w_i < 1)
    int nearWall[kRegions] = {};    // particles with gamma_i < 0.99
    Real minCover[kRegions] = {};   // smallest psi_i / (1 - gamma_i) (gamma_i < 0.99)
    Real maxCover[kRegions] = {};   // largest
    std::vector<Vec<2>> accById;    // a_i by particle id (fluid; walls and unset: NaN)
};

// withoutWalls: the same scene with its wall particles removed (INTEGRAL does not use them but for
// the wall-lattice terms; the guard must then switch those off).
WedgeResult wedgeLattice(IntegralPressureForm form, Real dp, bool withoutWalls = false) {
    CaseSettings cs = readCase(std::string(SPH_SOURCE_DIR) + "/tutorials/stillWater/wedge2D", true, true);
    PreProcessSettings& pre = *cs.preProcess;
    pre.dp = dp;
    auto r = geometry::buildInitialParticles<2>(pre, cs.physics, cs.schemes);
    if (withoutWalls) {
        ParticleSet<2> f;
        for (std::size_t i = 0; i < r.particles.size(); ++i)
            if (r.particles.type[i] == std::uint8_t(ParticleType::fluid))
                f.push_back(r.particles.x[i], r.particles.v[i], r.particles.rho[i], r.particles.mass[i],
                            r.particles.h[i], ParticleType::fluid, r.particles.id[i], r.particles.level[i]);
        r.particles = f;
    }
    // the elements, as sphPreProcess builds them (tank box + wedge polyline, hidden ones removed)
    const geometry::CaseSurfaces s = geometry::buildCaseSurfaces(pre, 2, cs.caseDir);
    BoundaryElementSet<2> e;
    for (const WallSpec& w : pre.walls) {
        if (w.kind == "box") {
            const Vec<2> lo{Real(w.box.min[0]), Real(w.box.min[1])}, hi{Real(w.box.max[0]), Real(w.box.max[1])};
            geometry::appendBoxTankElements<2>(w.name, lo, hi, w.openFaces, pre.dp, e);
        } else {
            for (const auto& l : s.walls2)
                if (l.name == w.name) geometry::appendPolylineElements(l, pre.dp, e);
        }
    }
    geometry::removeHiddenElements<2>(e, pre, s, pre.dp);

    const Real g = 9.81;
    PhysicsParameters<2> prm;
    prm.rho0 = r.rho0;
    prm.gamma = r.gamma;
    prm.c0 = r.c0;
    prm.B = r.B;
    prm.gravity = Vec<2>{0, -g};
    prm.h = r.h;
    prm.eta2 = 0.01 * prm.h * prm.h;
    prm.alpha = 0.01;
    const TaitEquationOfState eos{prm.rho0, prm.gamma, prm.B, prm.c0};
    const Vec<2> lo{Real(r.domain.min[0]), Real(r.domain.min[1])}, hi{Real(r.domain.max[0]), Real(r.domain.max[1])};
    Schemes sch = cs.schemes;
    sch.boundary = BoundaryType::integral;
    sch.densityDiffusion = DensityDiffusionType::none;
    ViscositySettings vs;
    IntegralBoundary<2> boundary(e, lo, hi);
    boundary.setSafetyDistance(dp / 4);   // as sphFoam
    const auto model = makeIntegralForceModel<2>(sch, vs, prm, &boundary, form);
    CellGrid<2> grid;
    grid.setup(lo, hi, model->support() * Real(1.05), 2);
    const ParticleSet<2> Q = sph::testing::sortedByCell(grid, r.particles);
    std::vector<Real> p, c;
    sph::testing::pressureAndSoundSpeed(Q, eos, p, c);
    ForceResult<2> out;
    model->evaluate(ForceInput<2>{Q, p, c, grid, prm, nullptr}, out);

    WedgeResult res;
    for (int k = 0; k < kRegions; ++k) res.minW[k] = res.minCover[k] = 1e30;
    std::int64_t maxId = 0;
    for (std::size_t i = 0; i < Q.size(); ++i) maxId = std::max(maxId, Q.id[i]);
    res.accById.assign(std::size_t(maxId + 1), Vec<2>{Real(NAN), Real(NAN)});
    const WendlandC2<2> W(prm.h);
    const Real band = 2 * prm.h;
    for (std::size_t i = 0; i < Q.size(); ++i) {
        if (Q.type[i] != std::uint8_t(ParticleType::fluid)) continue;
        const int k = region(Q.x[i], band);
        const Real a = norm(out.acc[i]) / g;
        res.maxAcc[k] = std::max(res.maxAcc[k], a);
        res.meanAcc[k] += a;
        ++res.count[k];
        if (k != 6) res.worstWalls = std::max(res.worstWalls, a);
        res.accById[std::size_t(Q.id[i])] = out.acc[i];
        const Vec<2> gg = boundary.gradGamma()[i];
        if (!(norm(gg) > 0)) continue;
        Vec<2> gw = Vec<2>::zero(), gf = Vec<2>::zero();
        Real psi = 0;
        for (std::size_t j = 0; j < Q.size(); ++j) {
            const Vec<2> xij = Q.x[i] - Q.x[j];
            const Real rr = norm(xij);
            if (!(rr < W.support()) || j == i) continue;
            if (Q.type[j] == std::uint8_t(ParticleType::fluid)) gf += (Q.mass[j] / Q.rho[j] * W.F(rr)) * xij;
            else {
                gw += (Q.mass[j] / Q.rho[j] * W.F(rr)) * xij;
                psi += Q.mass[j] / Q.rho[j] * W.W(rr);
            }
        }
        const Real rel = norm(gw + gg) / norm(gg);
        const Real gam = boundary.gamma()[i];
        {   // I-9w at w_i = 1: the symmetric form's acceleration minus (1/gamma_i) 2 p_i/rho_i d_i
            const Vec<2> full = form == IntegralPressureForm::symmetric
                                    ? out.acc[i] - (2 * std::max(p[i], Real(0)) / Q.rho[i] / gam) * (gw + gg)
                                    : out.acc[i];
            res.maxFull[k] = std::max(res.maxFull[k], norm(full) / g);
        }
        if (gam < 0.99 && Q.x[i][1] < Real(0.6) - band) {   // below the free surface's kernel layer
            ++res.nearWall[k];
            res.maxComplete[k] = std::max(res.maxComplete[k], norm(gf + gw) / norm(gg));
            if (IntegralWallLatticePressure::weight(psi, gam) < 1) ++res.offByGuard[k];
            res.minCover[k] = std::min(res.minCover[k], psi / (1 - gam));
            res.maxCover[k] = std::max(res.maxCover[k], psi / (1 - gam));
        }
        res.maxRel[k] = std::max(res.maxRel[k], rel);
        res.minW[k] = std::min(res.minW[k], IntegralWallLatticePressure::weight(psi, gam));
    }
    std::printf("wedge2D dp %.3f, %s%s: region  n  max|a|/g  mean|a|/g  max|d|/|grad gamma|  min w  "
                "[gamma<0.99: n  w<1  max|G^f+G^w|/|grad gamma|  psi/(1-gamma) min max]  max|a|/g at w=1\n", double(dp),
                form == IntegralPressureForm::symmetric ? "symmetric" : "wall lattice", withoutWalls ? ", no wall particles" : "");
    for (int k = 0; k < kRegions; ++k) {
        if (res.count[k]) res.meanAcc[k] /= res.count[k];
        std::printf("  %-13s %5d  %8.4f  %8.4f  %10.4g  %6.3f   %4d %4d  %8.2e  %6.3f %6.3f   %8.4f\n", regionName[k],
                    res.count[k], double(res.maxAcc[k]), double(res.meanAcc[k]), double(res.maxRel[k]),
                    double(res.minW[k]), res.nearWall[k], res.offByGuard[k], double(res.maxComplete[k]),
                    double(res.minCover[k]), double(res.maxCover[k]), double(res.maxFull[k]));
    }
    return res;
}

} // namespace

// Measured at dp 0.02 (max |a_i|/g; symmetric / I-9w at w_i = 1): tank walls 1.27 / 0.084, tank
// corners 2.45 / 0.073, slopes 16.2 / 0.31, apex 10.5 / 0.31, feet 18.5 / 0.20
// (docs/boundary-conditions.md "The wall-lattice form (I-9w) on the wedge"). On the initial state
// fluid and wall particles are one lattice everywhere, the slopes included (|G^f_i + G^w_i| <
// 1e-13 |grad gamma_i| below the surface layer): there d_i = G^w_i + grad gamma_i IS the fluid's
// defect, although on the staircase |d_i| is 0.3-3 |grad gamma_i|. The guard of sessions 6-7 (on
// |d_i|, kNone 0.5) took the slopes for a wall without wall particles and left the symmetric
// form's 10-18 g there; the coverage guard (psi_i against 1 - gamma_i) sees the wall particles.
// Bounds: the lattice's completeness to round-off (1e-9 of |grad gamma_i|, the sums are O(1/h));
// the guard fully on for every particle by a wall (the wall particles fill every wall of this
// case: psi_i/(1 - gamma_i) measured in [0.39, 6.7] where gamma_i < 0.99, kFull 0.3); I-9w then below
// 0.5 g in every wall region (what is left is the first-moment error of the hydrostatic
// variation, p_j - p_i ~ rho g |x_ij|, on the staircase: 0.31 g measured, the tank's 0.1 g bound
// of IntegralTankLattice3D scaled by the staircase's larger |d|) and never above the symmetric
// form; without the wall particles the guard must switch the correction off: the wall-lattice
// form then gives the symmetric form's accelerations (to round-off).
TEST(IntegralWedgeLattice2D, PressureFormsOnTheInitialState) {
    const WedgeResult sym = wedgeLattice(IntegralPressureForm::symmetric, 0.02);
    const WedgeResult wl = wedgeLattice(IntegralPressureForm::wallLattice, 0.02);
    for (int k = 1; k < 6; ++k) {
        EXPECT_LT(sym.maxComplete[k], 1e-9) << regionName[k];
        EXPECT_EQ(wl.offByGuard[k], 0) << regionName[k];
        EXPECT_LT(wl.maxAcc[k], 0.5) << regionName[k];
        EXPECT_LE(wl.maxAcc[k], sym.maxAcc[k] + 1e-9) << regionName[k];
        EXPECT_LT(sym.maxFull[k], 0.5) << regionName[k];
    }
}

TEST(IntegralWedgeLattice2D, GuardSwitchesTheCorrectionOffWithoutWallParticles) {
    const WedgeResult sym = wedgeLattice(IntegralPressureForm::symmetric, 0.02, true);
    const WedgeResult wl = wedgeLattice(IntegralPressureForm::wallLattice, 0.02, true);
    ASSERT_EQ(sym.accById.size(), wl.accById.size());
    Real worst = 0;
    int compared = 0;
    for (std::size_t k = 0; k < sym.accById.size(); ++k) {
        if (std::isnan(sym.accById[k][0])) continue;
        worst = std::max(worst, norm(sym.accById[k] - wl.accById[k]) / Real(9.81));
        ++compared;
    }
    EXPECT_GT(compared, 2000);
    EXPECT_LT(worst, 1e-9);
    // and those accelerations are the symmetric form's start-up (several g on the slopes), which
    // the correction would otherwise have removed
    EXPECT_GT(wl.maxAcc[3], 5);
}
