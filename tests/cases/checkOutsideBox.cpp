// checkOutsideBox CASE XMIN YMIN ZMIN XMAX YMAX ZMAX MARGIN      (3-D)
// For the case tests of tests/cases/CMakeLists.txt with a solid box in the flow (the SPHERIC 2
// obstacle): in every written time folder no fluid particle lies more than MARGIN inside the
// box [XMIN, XMAX] x [YMIN, YMAX] x [ZMIN, ZMAX], i.e. none has crossed the body's walls (sphCheck
// inside checks the tank). Also fails when no time folder after 0 was written. Prints, per
// folder, the count inside and the deepest particle; exit 0 when all hold.
#include "io/StateFile.h"
#include "io/TimeFolders.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace fs = std::filesystem;
using namespace sph;

int main(int argc, char** argv) {
    if (argc != 9) {
        std::fprintf(stderr, "usage: checkOutsideBox CASE XMIN YMIN ZMIN XMAX YMAX ZMAX MARGIN\n");
        return 2;
    }
    try {
        const fs::path caseDir = argv[1];
        double lo[3], hi[3];
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::atof(argv[2 + k]);
            hi[k] = std::atof(argv[5 + k]);
        }
        const double margin = std::atof(argv[8]);
        int folders = 0, failures = 0;
        for (const auto& tf : listTimeFolders(caseDir)) {
            if (tf.time <= 0 || !fs::exists(tf.path / "state.h5")) continue;
            ParticleSet<3> P;
            StateInfo info;
            readStateFile<3>(tf.path / "state.h5", P, info);
            std::size_t inside = 0;
            double deepest = -1e300;
            long long deepestId = -1;
            for (std::size_t i = 0; i < P.size(); ++i) {
                if (P.type[i] != std::uint8_t(ParticleType::fluid)) continue;
                double depth = 1e300;   // distance to the nearest face, > 0 inside the box
                for (int k = 0; k < 3; ++k) depth = std::min({depth, P.x[i][k] - lo[k], hi[k] - P.x[i][k]});
                if (depth > deepest) {
                    deepest = depth;
                    deepestId = P.id[i];
                }
                inside += depth > margin;
            }
            ++folders;
            failures += inside > 0;
            std::printf("  t = %g: %zu fluid particles more than %g inside the box; deepest: particle %lld at %g%s\n",
                        tf.time, inside, margin, deepestId, deepest, inside ? "  <-- fails" : "");
        }
        std::printf("checkOutsideBox: %d time folders, %d fail\n", folders, failures);
        return failures || folders == 0 ? 1 : 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "checkOutsideBox: %s\n", e.what());
        return 2;
    }
}
