#pragma once
// What every function object needs to know about the case besides the particles: where to
// write, the kernel, the equation of state, gravity, the particle spacing and the domain.
// One context serves the runtime (sphFoam) and the offline (sphPostProcess) paths, so both
// compute the same numbers from the same particles.

#include "core/Settings.h"

#include <filesystem>
#include <string>
#include <vector>

namespace sph {

struct CaseSettings;
struct StateInfo;

struct FunctionContext {
    std::filesystem::path caseDir;
    std::filesystem::path dictFile;     // the file that defined the functions (for messages)
    int dimension = 0;
    KernelType kernel = KernelType::wendlandC2;
    double hOverDp = 1.3;
    // Tait equation of state p = B ((rho/rho0)^gamma - 1).
    double rho0 = 1000, B = 0, gamma = 7;
    Vector3 gravity{0, 0, 0};
    double dp = 0;                      // base particle spacing (state scalar `dp`)
    bool hasDomain = false;             // state scalars domainMin*/domainMax*
    Vector3 domainMin{0, 0, 0}, domainMax{0, 0, 0};
    double startTime = 0;               // the time the run (or the post-processing) starts from
    ViscositySettings viscosity;        // for the viscous part of wall forces
    // Wall patches (state string `wallPatches`): name, particle id range [first, first+count)
    // and the wall box's inner faces; face >= 0 selects one face of the box (forces' "tank.left").
    struct WallPatch {
        std::string name;
        long long first = 0, count = 0;
        Vector3 boxMin{0, 0, 0}, boxMax{0, 0, 0};
        int faceAxis = -1;        // -1: the whole wall entry
        bool faceMax = false;     // the max side of faceAxis (right, back/top)
    };
    std::vector<WallPatch> wallPatches;
    // Bodies (state string `bodyPatches`): name and body particle id range [first, first+count)
    // (bodies come after the fluid, in dictionary order); no faces (faceAxis -1).
    std::vector<WallPatch> bodyPatches;
    // The wall treatment (sphSchemes `boundary`): forces sums what that treatment exerts on
    // the walls, recomputed from the sampled particles and constant/ (functions/Forces.h).
    BoundaryType boundary = BoundaryType::dbc;
};

// rho0, B, gamma, dp and the domain from the state file's scalars (as sphPreProcess wrote
// them and sphFoam carries them on); where a scalar is missing, from physicalProperties and
// sphSchemes (B = c0^2 rho0 / gamma with c0 given or coefSound sqrt(|g| Hfluid)). Throws
// RunError if B or dp cannot be found. dictFile defaults to <case>/system/controlDict.
FunctionContext makeFunctionContext(const CaseSettings& settings, const StateInfo& start);

} // namespace sph
