// checkRegionLevels CASE sphere CX CY CZ R DEPTH OUTER LEVEL          (3-D)
// checkRegionLevels CASE boxDistance XMIN YMIN XMAX YMAX DIST DEPTH OUTER LEVEL   (2-D)
// checkRegionLevels CASE boxDistance3D XMIN YMIN ZMIN XMAX YMAX ZMAX DIST CLEAR DEPTH OUTER LEVEL (3-D)
// For the refinement-region cases of tests/cases/CMakeLists.txt (docs/variable-resolution.md):
// the region is, analytically, the inside of a sphere (a closed-surface region,
// refinement_surfaceRegion3D) or the points outside a box within DIST of it (distanceTo a body,
// refinement_bodyRegion2D). s(x) is the signed depth of x into the region (R - |x - C|, or
// DIST - distance to the box, for points outside the box). In every written time folder after 0
// (the adapt step runs before each write):
//   - every fluid particle with s(x) > DEPTH is at level >= LEVEL (it split on entering);
//   - every refined fluid particle has s(x) >= -OUTER (OUTER: the hysteresis margin plus the
//     daughters' offset; farther out a refined particle must have coalesced);
//   - at least one folder is checked, and it has particles deeper than DEPTH (boxDistance3D: the
//     folders written before the flow reaches the band may be empty; at least one is not).
// Prints the counts; exit 0 when all hold.
#include "io/StateFile.h"
#include "io/TimeFolders.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>

namespace fs = std::filesystem;
using namespace sph;

namespace {

template <int D>
int check(const fs::path& caseDir, const std::function<double(const Vec<D>&)>& depthOf, double depth, double outer,
          int level, bool everyFolderFilled = true) {
    int folders = 0, failures = 0, filled = 0;
    for (const auto& tf : listTimeFolders(caseDir)) {
        if (tf.time <= 0 || !fs::exists(tf.path / "state.h5")) continue;
        ParticleSet<D> P;
        StateInfo info;
        readStateFile<D>(tf.path / "state.h5", P, info);
        std::size_t deep = 0, deepCoarse = 0, ref = 0, refFar = 0;
        for (std::size_t i = 0; i < P.size(); ++i) {
            if (P.type[i] != std::uint8_t(ParticleType::fluid)) continue;
            const double s = depthOf(P.x[i]);
            if (s > depth) {
                ++deep;
                if (P.level[i] < level) ++deepCoarse;
            }
            if (P.level[i] > 0) {
                ++ref;
                if (s < -outer) ++refFar;
            }
        }
        ++folders;
        filled += deep > 0;
        const bool bad = deepCoarse > 0 || refFar > 0 || (deep == 0 && everyFolderFilled);
        failures += bad;
        std::printf("  t = %g: %zu fluid particles deeper than %g in the region, %zu below level %d; %zu refined, %zu "
                    "farther than %g outside%s\n",
                    tf.time, deep, depth, deepCoarse, level, ref, refFar, outer, bad ? "  <-- fails" : "");
    }
    std::printf("checkRegionLevels: %d time folders, %d fail\n", folders, failures);
    return failures || filled < 1 ? 1 : 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        const std::string shape = argc > 2 ? argv[2] : "";
        if (shape == "sphere" && argc == 10) {
            const Vec<3> c{{std::stod(argv[3]), std::stod(argv[4]), std::stod(argv[5])}};
            const double R = std::stod(argv[6]);
            return check<3>(argv[1], [&](const Vec<3>& x) { return R - norm(x - c); }, std::stod(argv[7]),
                            std::stod(argv[8]), std::stoi(argv[9]));
        }
        if (shape == "boxDistance" && argc == 11) {
            const double lo[2] = {std::stod(argv[3]), std::stod(argv[4])}, hi[2] = {std::stod(argv[5]), std::stod(argv[6])};
            const double dist = std::stod(argv[7]);
            auto s = [&](const Vec<2>& x) {
                double out2 = 0;
                for (int a = 0; a < 2; ++a) {
                    const double d = std::max(lo[a] - x[a], x[a] - hi[a]);
                    if (d > 0) out2 += d * d;
                }
                return out2 > 0 ? dist - std::sqrt(out2) : -1e300;   // inside the box: body, not region
            };
            return check<2>(argv[1], s, std::stod(argv[8]), std::stod(argv[9]), std::stoi(argv[10]));
        }
        if (shape == "boxDistance3D" && argc == 14) {
            // 3-D box on the floor z = ZMIN (the SPHERIC 2 obstacle). The wall clearance at
            // splitting holds a mother coarse within about 0.7 dp of a wall (the icosahedron's
            // lowest daughter, SplittingWallClearance.h), so points within CLEAR of the box or of
            // the floor, and points beside the box (y outside [YMIN, YMAX], where the band can
            // reach the tank's side walls) have s clamped to DEPTH: never required to be refined,
            // but still checked for refined particles far outside the band.
            double lo[3], hi[3];
            for (int a = 0; a < 3; ++a) lo[a] = std::stod(argv[3 + a]), hi[a] = std::stod(argv[6 + a]);
            const double dist = std::stod(argv[9]), clear = std::stod(argv[10]), dep = std::stod(argv[11]);
            auto s = [&](const Vec<3>& x) {
                double out2 = 0;
                for (int a = 0; a < 3; ++a) {
                    const double d = std::max(lo[a] - x[a], x[a] - hi[a]);
                    if (d > 0) out2 += d * d;
                }
                if (out2 == 0) return -1e300;   // inside the box: body, not region
                const double r = std::sqrt(out2);
                const bool held = r < clear || x[2] - lo[2] < clear || x[1] < lo[1] || x[1] > hi[1];
                return held ? std::min(dist - r, dep) : dist - r;
            };
            // the band fills when the surge arrives: folders before that are checked for stray
            // refined particles only, and at least one must have particles deeper than DEPTH
            return check<3>(argv[1], s, dep, std::stod(argv[12]), std::stoi(argv[13]), false);
        }
        std::fprintf(stderr, "usage: checkRegionLevels CASE sphere CX CY CZ R DEPTH OUTER LEVEL\n"
                             "       checkRegionLevels CASE boxDistance XMIN YMIN XMAX YMAX DIST DEPTH OUTER LEVEL\n"
                             "       checkRegionLevels CASE boxDistance3D XMIN YMIN ZMIN XMAX YMAX ZMAX DIST CLEAR DEPTH "
                             "OUTER LEVEL\n");
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "checkRegionLevels: %s\n", e.what());
        return 1;
    }
}
