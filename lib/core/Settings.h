#pragma once
// Typed contents of the case dictionaries (DESIGN.md section 2). io/ fills these from YAML
// and validates them; everything else only sees these structs, never a file format.
// Defaults here are the documented defaults of DESIGN.md.

#include <array>
#include <string>
#include <vector>

namespace sph {

using Vector3 = std::array<double, 3>;  // 2-D cases use the first two components; [2] = 0

// ---------------------------------------------------------------- system/controlDict
enum class StartFrom { startTime, latestTime };
enum class WriteControl { adjustableRunTime, runTime, timeStep };

struct FunctionObjectSpec {
    std::string name;          // the key under `functions:`
    std::string type;          // probes | waterHeight | forces
    std::vector<std::string> fields;            // probes
    std::vector<Vector3> locations;             // probes: probeLocations; waterHeight: locations
    double sampleInterval = 0;                  // 0 = every step
    std::vector<std::string> patches;           // forces
    Vector3 CofR{0, 0, 0};                      // forces
    int line = 0;                               // where it was defined, for later messages
};

// Limits of the stability guard (docs/stability.md). Optional sub-dictionary
// `stabilityGuard` of controlDict; not part of DESIGN.md's required keys.
struct StabilityGuardSettings {
    double rhoMinRatio = 0.7;      // density band [0.7, 1.3] rho0, as DualSPHysics for water
    double rhoMaxRatio = 1.3;
    double minDeltaTRatio = 1e-3;  // deltaT below this fraction of the first step's = collapse
};

struct ControlSettings {
    std::string application = "sphFoam";
    StartFrom startFrom = StartFrom::latestTime;
    double startTime = 0;
    double endTime = 0;                  // required
    bool deltaTAuto = true;              // deltaT: auto
    double deltaT = 0;                   // fixed step when deltaTAuto is false
    double maxCo = 0.2;
    WriteControl writeControl = WriteControl::adjustableRunTime;
    double writeInterval = 0;            // required; seconds, or steps for timeStep
    bool writeVtk = true;
    bool writeHdf5 = true;
    int purgeWrite = 0;
    int threads = 0;                     // 0 = auto
    StabilityGuardSettings guard;
    std::vector<FunctionObjectSpec> functions;
};

// ---------------------------------------------------------- constant/physicalProperties
struct EquationOfStateSettings {
    std::string type = "tait";
    double gamma = 7;
    bool c0Auto = true;                  // c0 = coefSound * sqrt(g * Hfluid)
    double c0 = 0;
    double coefSound = 10;
};

enum class ViscosityType { artificial, laminar };

struct ViscositySettings {
    ViscosityType type = ViscosityType::artificial;
    double alpha = 0.01;                 // artificial (Monaghan 1992)
    double nu = 1.0e-6;                  // laminar (Lo & Shao 2002), m^2/s
};

struct PhysicalProperties {
    int dimension = 0;                   // required: 2 | 3
    double rho0 = 0;                     // required
    Vector3 gravity{0, 0, 0};            // required
    EquationOfStateSettings equationOfState;
    ViscositySettings viscosity;
};

// ------------------------------------------------------------------- system/sphSchemes
enum class KernelType { wendlandC2, cubicSpline, quinticSpline };
enum class BoundaryType { dbc, lust, integral };
enum class DensityDiffusionType { none, molteni, fourtakas };
enum class TimeScheme { symplectic, verlet };

struct Schemes {
    KernelType kernel = KernelType::wendlandC2;
    double hOverDp = 1.3;
    BoundaryType boundary = BoundaryType::dbc;
    DensityDiffusionType densityDiffusion = DensityDiffusionType::molteni;
    double delta = 0.1;
    TimeScheme timeScheme = TimeScheme::symplectic;
};

std::string toString(KernelType);
std::string toString(BoundaryType);
std::string toString(DensityDiffusionType);
std::string toString(TimeScheme);
std::string toString(ViscosityType);
std::string toString(WriteControl);
std::string toString(StartFrom);

// -------------------------------------------------------------- system/preProcessDict
struct Box {
    Vector3 min{0, 0, 0};
    Vector3 max{0, 0, 0};
};

// Faces of a box, for `open:`. 2-D: left/right = x, bottom/top = y.
// 3-D: left/right = x, front/back = y, bottom/top = z. xMin..zMax are accepted as well.
enum BoxFace : unsigned {
    faceXMin = 1u << 0, faceXMax = 1u << 1,
    faceYMin = 1u << 2, faceYMax = 1u << 3,
    faceZMin = 1u << 4, faceZMax = 1u << 5,
};

struct WallSpec {
    std::string name;
    std::string kind;                    // "box" (others arrive with the CGAL issue)
    Box box;
    unsigned openFaces = 0;              // BoxFace bits
    std::string file;                    // stl/obj/off: path relative to the case
    int line = 0;
};

struct FluidSpec {
    std::string name;
    std::string kind;                    // "box" | "fillBelow"
    Box box;
    double level = 0;                    // fillBelow: free-surface height (last coordinate)
    std::string file;
    int line = 0;
};

struct PreProcessSettings {
    double dp = 0;                       // required
    bool domainGiven = false;
    Box domain;                          // default: walls' bounding box grown by the support
    std::vector<WallSpec> walls;         // required
    std::vector<FluidSpec> fluids;       // required (`fluid:`)
};

} // namespace sph
