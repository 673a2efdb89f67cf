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
    int offByGuard[kRegions] = {};  // particles with gamma_i < 0.99 the |d| guard switches off (w_i = 0)
    int nearWall[kRegions] = {};    // particles with gamma_i < 0.99
};

WedgeResult wedgeLattice(IntegralPressureForm form, Real dp) {
    CaseSettings cs = readCase(std::string(SPH_SOURCE_DIR) + "/tutorials/stillWater/wedge2D", true, true);
    PreProcessSettings& pre = *cs.preProcess;
    pre.dp = dp;
    auto r = geometry::buildInitialParticles<2>(pre, cs.physics, cs.schemes);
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
    for (int k = 0; k < kRegions; ++k) res.minW[k] = 1;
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
        const Vec<2> gg = boundary.gradGamma()[i];
        if (!(norm(gg) > 0)) continue;
        Vec<2> gw = Vec<2>::zero(), gf = Vec<2>::zero();
        for (std::size_t j = 0; j < Q.size(); ++j) {
            const Vec<2> xij = Q.x[i] - Q.x[j];
            const Real rr = norm(xij);
            if (!(rr < W.support()) || j == i) continue;
            if (Q.type[j] == std::uint8_t(ParticleType::fluid)) gf += (Q.mass[j] / Q.rho[j] * W.F(rr)) * xij;
            else gw += (Q.mass[j] / Q.rho[j] * W.F(rr)) * xij;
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
            if (IntegralWallLatticePressure::weight(norm2(gw + gg), norm2(gg)) == 0) ++res.offByGuard[k];
        }
        res.maxRel[k] = std::max(res.maxRel[k], rel);
        res.minW[k] = std::min(res.minW[k], IntegralWallLatticePressure::weight(norm2(gw + gg), norm2(gg)));
    }
    std::printf("wedge2D dp %.3f, %s: region  n  max|a|/g  mean|a|/g  max|d|/|grad gamma|  min w  "
                "[gamma<0.99: n  w=0  max|G^f+G^w|/|grad gamma|]  max|a|/g at w=1\n", double(dp),
                form == IntegralPressureForm::symmetric ? "symmetric" : "wall lattice");
    for (int k = 0; k < kRegions; ++k) {
        if (res.count[k]) res.meanAcc[k] /= res.count[k];
        std::printf("  %-13s %5d  %8.4f  %8.4f  %10.4g  %6.3f   %4d %4d  %8.2e   %8.4f\n", regionName[k], res.count[k],
                    double(res.maxAcc[k]), double(res.meanAcc[k]), double(res.maxRel[k]), double(res.minW[k]),
                    res.nearWall[k], res.offByGuard[k], double(res.maxComplete[k]), double(res.maxFull[k]));
    }
    return res;
}

} // namespace

// Measured at dp 0.02 (max |a_i|/g; symmetric / wall lattice (I-9w with its guard) / I-9w at w_i = 1):
// tank walls 1.27 / 0.71 / 0.084, tank corners 2.45 / 0.99 / 0.073, slopes 16.2 / 16.2 / 0.31,
// apex 10.5 / 10.5 / 0.31, feet 18.5 / 18.5 / 0.20 (docs/boundary-conditions.md "The
// wall-lattice form (I-9w) on the wedge"). On the initial state fluid and wall particles are one lattice everywhere,
// the slopes included (|G^f_i + G^w_i| < 1e-13 |grad gamma_i| below the surface layer): there
// d_i = G^w_i + grad gamma_i IS the fluid's defect, yet on the staircase |d_i| is 0.3-3 |grad gamma_i|,
// beyond the guard's kNone = 0.5, so the guard takes the slopes for a wall without wall particles
// and leaves the symmetric form's 10-18 g there: the start-up on the slopes is the symmetric form's
// under both forms, and what makes I-9w worse in the runs comes later (docs: the 2 s runs).
// Bounds (what must hold, not the defects measured above, which the printout reports): the
// lattice's completeness to round-off (1e-9 of |grad gamma_i|, the sums are O(1/h)); I-9w with
// its guard never above the symmetric form on this state (w_i in [0, 1] scales a correction that,
// on a complete lattice, removes the defect of the uniform part); at w_i = 1 below 0.5 g in every
// wall region (what is left is the first-moment error of the hydrostatic variation, p_j - p_i ~
// rho g |x_ij|, on the staircase: 0.31 g measured, the tank's 0.1 g bound of
// IntegralTankLattice3D scaled by the staircase's larger |d|).
TEST(IntegralWedgeLattice2D, PressureFormsOnTheInitialState) {
    const WedgeResult sym = wedgeLattice(IntegralPressureForm::symmetric, 0.02);
    const WedgeResult wl = wedgeLattice(IntegralPressureForm::wallLattice, 0.02);
    for (int k = 1; k < 6; ++k) {
        EXPECT_LT(sym.maxComplete[k], 1e-9) << regionName[k];
        EXPECT_LE(wl.maxAcc[k], sym.maxAcc[k] + 1e-9) << regionName[k];
        EXPECT_LT(sym.maxFull[k], 0.5) << regionName[k];
    }
}
