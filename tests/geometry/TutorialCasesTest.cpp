// The tutorial and benchmark cases parse and build the particle counts their dictionaries and
// docs/tutorials.md state (reads the dictionaries in place; writes nothing).

#include "geometry/InitialParticles.h"
#include "io/CaseDictionaries.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sph;

namespace {

struct Expected {
    const char* dir;
    std::size_t fluid, wall;
    double Hfluid;
    std::size_t warnings = 0;   // spheric2DamBreak3D at dp 0.04: its 3.22 m tank is not a multiple of dp
};

template <int D>
void check(const CaseSettings& cs, const Expected& e) {
    geometry::BuildOptions options;
    options.caseDir = cs.caseDir;   // surface files in constant/triSurface
    auto r = geometry::buildInitialParticles<D>(*cs.preProcess, cs.physics, cs.schemes, options);
    EXPECT_EQ(r.nFluid, e.fluid) << e.dir;
    EXPECT_EQ(r.nWall, e.wall) << e.dir;
    EXPECT_NEAR(r.Hfluid, e.Hfluid, 1e-9) << e.dir;
    EXPECT_NEAR(r.c0, cs.physics.equationOfState.coefSound * std::sqrt(9.81 * e.Hfluid), 1e-9);
    std::string all;
    for (const auto& w : r.warnings) all += "\n  " + w;
    EXPECT_EQ(r.warnings.size(), e.warnings) << e.dir << ":" << all;
}

} // namespace

TEST(TutorialCases, buildTheDocumentedParticleCounts) {
    const Expected cases[] = {
        {"tutorials/damBreak/damBreak2D", 5000, 2436, 2.0},
        {"tutorials/damBreak/damBreak3D", 3080, 14880, 0.3},
        {"tutorials/stillWater/stillWater2D", 4800, 738, 1.5},
        {"tests/benchmarks/cases/damBreak2D_dsph", 5000, 1818, 2.0},
        // Issue 3's geometry tutorials at their coarse default dp (counts in their preProcessDicts).
        {"tutorials/damBreak/spheric2DamBreak3D", 10500, 32921, 0.56, 1},
        {"tutorials/stillWater/wedge2D", 674, 394, 0.6},
    };
    for (const Expected& e : cases) {
        const CaseSettings cs = readCase(std::filesystem::path(SPH_SOURCE_DIR) / e.dir, true, true);
        ASSERT_TRUE(cs.preProcess.has_value());
        if (cs.physics.dimension == 3) check<3>(cs, e);
        else check<2>(cs, e);
    }
}
