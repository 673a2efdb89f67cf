// Boundary elements hidden inside another wall are removed: the wetted surface of the wedge2D
// tutorial (a wedge standing on the floor of an open-top tank) and of SPHERIC test 2 (a box
// obstacle on the floor of a closed tank), against their exact wetted lengths and areas.

#include "geometry/BoundaryElements.h"
#include "geometry/CaseSurfaces.h"
#include "geometry/HiddenBoundaryElements.h"
#include "io/CaseDictionaries.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace sph;

namespace {

template <int D>
BoundaryElementSet<D> caseElements(const CaseSettings& cs, std::size_t& hidden) {
    const PreProcessSettings& pre = *cs.preProcess;
    const geometry::CaseSurfaces s = geometry::buildCaseSurfaces(pre, D, cs.caseDir);
    BoundaryElementSet<D> e;
    for (const WallSpec& w : pre.walls) {
        if (w.kind == "box") {
            Vec<D> lo, hi;
            for (int k = 0; k < D; ++k) {
                lo[k] = w.box.min[k];
                hi[k] = w.box.max[k];
            }
            geometry::appendBoxTankElements<D>(w.name, lo, hi, w.openFaces, pre.dp, e);
        } else if constexpr (D == 3) {
            for (const auto& t : s.walls3)
                if (t.name == w.name) geometry::appendSurfaceElements(t, pre.dp, e);
        } else {
            for (const auto& l : s.walls2)
                if (l.name == w.name) geometry::appendPolylineElements(l, pre.dp, e);
        }
    }
    hidden = geometry::removeHiddenElements<D>(e, pre, s, pre.dp);
    return e;
}

template <int D>
double patchArea(const BoundaryElementSet<D>& e, const std::string& name) {
    double a = 0;
    for (std::size_t i = 0; i < e.size(); ++i)
        if (e.patches[std::size_t(e.patch[i])] == name) a += e.area[i];
    return a;
}

} // namespace

TEST(HiddenBoundaryElements, wedgeOnTheFloor2D) {
    const CaseSettings cs = readCase(std::string(SPH_SOURCE_DIR) + "/tutorials/stillWater/wedge2D", false, true);
    std::size_t hidden = 0;
    const auto e = caseElements<2>(cs, hidden);
    // Tank [0, 2] x [0, 1], open top: walls 1 + 2 + 1 = 4 m, minus the wedge's foot [0.6, 1.4]
    // (on the dp = 0.04 lattice: element edges fall on 0.6 and 1.4, so the cut is exact).
    EXPECT_NEAR(patchArea(e, "tank"), 4.0 - 0.8, 1e-12);
    // Wedge (0.6, 0), (1.4, 0), (1, 0.25): its two slopes only, the bottom edge lies on the floor.
    EXPECT_NEAR(patchArea(e, "wedge"), 2 * std::hypot(0.4, 0.25), 1e-12);
    EXPECT_EQ(hidden, 20u + 20u);   // 0.8 / 0.04 floor segments and as many of the wedge's base
}

TEST(HiddenBoundaryElements, obstacleOnTheFloor3D) {
    const CaseSettings cs =
        readCase(std::string(SPH_SOURCE_DIR) + "/tutorials/damBreak/spheric2DamBreak3D", false, true);
    std::size_t hidden = 0;
    const auto e = caseElements<3>(cs, hidden);
    const double ax = 0.8245 - 0.6635, ay = 0.6985 - 0.2955, az = 0.161;
    // The obstacle's wetted area: its surface without the base on the floor (exact: the base's
    // triangles all face the floor); to 1e-6 m^2 because the STL stores its corners as 32-bit
    // floats (coordinates rounded by ~5e-8 m: an area error of about perimeter x 5e-8).
    EXPECT_NEAR(patchArea(e, "obstacle"), 2 * (ax * az + ay * az) + ax * ay, 1e-6);
    // The tank: 2 (3.22 + 3.22 + 1) m^2 minus the obstacle's footprint; the footprint's edges are
    // not on the dp = 0.04 element grid, so elements are kept or dropped by their centre: the
    // error is at most the rim's elements, (2 ax + 2 ay) dp / 2.
    const double tank = 2 * (3.22 * 1 + 3.22 * 1 + 1 * 1);
    EXPECT_NEAR(patchArea(e, "tank"), tank - ax * ay, (ax + ay) * 0.04);
    EXPECT_GT(hidden, 0u);
}
