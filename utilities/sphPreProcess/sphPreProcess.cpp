// sphPreProcess: builds the initial particles of a case from system/preProcessDict,
// constant/physicalProperties and system/sphSchemes, and writes 0/state.h5, 0/particles.vtp
// and <case>.pvd. Usage: sphPreProcess [-case DIR]
//
// Everything is read, validated and built before anything is written: on bad input the case
// directory is left untouched and one line "sphPreProcess: <message>" goes to stderr.

#include "core/InputError.h"
#include "geometry/InitialParticles.h"
#include "io/Banner.h"
#include "io/BoundaryParticlesFile.h"
#include "io/CaseDictionaries.h"
#include "io/StateFile.h"
#include "io/TimeFolders.h"
#include "io/VtpWriter.h"
// ---- BEGIN boundary elements and bodies: includes (BE helper) ----
#include "bodies/BodyMassProperties.h"
#include "geometry/BoundaryElements.h"
#include "geometry/HiddenBoundaryElements.h"
#include "geometry/CaseSurfaces.h"
#include "io/BodiesFile.h"
#include "io/BoundaryElementsFile.h"
// ---- END boundary elements and bodies: includes ----

#include <chrono>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <sys/resource.h>

#ifndef SPH_VERSION
#define SPH_VERSION "unknown"
#endif

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

const char* usage =
    "Usage: sphPreProcess [-case DIR]\n"
    "  Builds the initial particles of the case DIR (default: the current directory) from\n"
    "  system/preProcessDict, constant/physicalProperties and system/sphSchemes, and writes\n"
    "  0/state.h5, 0/particles.vtp and <case>.pvd (see docs/preprocessing.md).\n";

std::string vec(const sph::Vector3& v, int dim) {
    std::ostringstream s;
    s << "(";
    for (int k = 0; k < dim; ++k) s << (k ? " " : "") << v[k];
    s << ")";
    return s.str();
}

std::string megabytes(double bytes) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(bytes < 1e7 ? 2 : 1) << bytes / (1024.0 * 1024.0) << " MB";
    return s.str();
}

std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// The collection writePvd writes: <case>/<name of the case folder>.pvd.
fs::path pvdName(const fs::path& caseDir) {
    std::error_code ec;
    fs::path abs = fs::weakly_canonical(fs::absolute(caseDir, ec), ec);
    if (!abs.has_filename()) abs = abs.parent_path();
    return caseDir / (abs.filename().string() + ".pvd");
}

double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

template <int D>
int run(const sph::CaseSettings& cs, Clock::time_point start) {
    using namespace sph;
    const fs::path& caseDir = cs.caseDir;
    geometry::BuildOptions options;
    options.preProcessFile = (caseDir / "system" / "preProcessDict").string();
    options.physicalPropertiesFile = (caseDir / "constant" / "physicalProperties").string();
    options.caseDir = caseDir;

    const geometry::InitialParticles<D> r =
        geometry::buildInitialParticles<D>(*cs.preProcess, cs.physics, cs.schemes, options);
    const auto built = Clock::now();

    const fs::path zero = caseDir / "0";
    std::error_code ec;
    if (fs::exists(zero, ec) && !fs::is_directory(zero, ec))
        throw RunError("'" + zero.string() + "' exists and is not a directory");
    std::vector<std::string> warnings = r.warnings;
    std::vector<TimeFolder> later;
    for (const TimeFolder& t : listTimeFolders(caseDir))
        if (t.time > 0) later.push_back(t);
    if (!later.empty())
        warnings.push_back("time folders after 0 exist (" + later.front().path.filename().string() +
                           (later.size() > 1 ? " .. " + later.back().path.filename().string() : "") +
                           "): sphFoam with startFrom latestTime continues from " +
                           later.back().path.filename().string() +
                           "; run Allclean first to start from these particles");

    std::ostream& os = std::cout;
    printBanner(os, "sphPreProcess", caseDir);
    os << describe(cs) << "\n";

    os << "Particles\n";
    os << "    dp               " << r.dp << "\n"
       << "    h                " << r.h << " (hOverDp " << cs.schemes.hOverDp << ")\n"
       << "    support radius   " << r.supportRadius << " (" << toString(cs.schemes.kernel)
       << ")\n"
       << "    wall layers      " << r.nLayers << "\n"
       << "    lattice origin   (";
    for (int k = 0; k < D; ++k) os << (k ? " " : "") << r.latticeOrigin[k];
    os << ")\n";
    for (const geometry::EntryCount& e : r.entries) {
        os << "    " << (e.wall ? "wall  " : (e.body ? "body  " : "fluid ")) << std::left << std::setw(14) << e.name
           << std::right << std::setw(10) << e.count << " particles  (" << e.kind;
        if (e.alreadyFilled) os << ", " << e.alreadyFilled << " points filled by earlier entries";
        if (e.clipped) os << ", " << e.clipped << (e.body ? " points in walls" : " points in walls or outside");
        os << ")\n";
    }
    const std::size_t n = r.particles.size();
    os << "    walls            " << r.nWall << "\n"
       << "    fluid            " << r.nFluid << "\n"
       << "    bodies           " << r.nBody << "\n"
       << "    total            " << n << "\n"
       << "    domain           min " << vec(r.domain.min, D) << " max " << vec(r.domain.max, D)
       << (r.domainGiven ? "" : " (walls' bounds grown by the support radius)") << "\n\n";

    os << "Hydrostatic start\n"
       << "    |g|              " << r.gravity << "\n"
       << "    Hfluid           " << r.Hfluid << "\n"
       << "    c0               " << r.c0
       << (r.c0Auto ? " (auto: coefSound " + num(cs.physics.equationOfState.coefSound) +
                          " * sqrt(g Hfluid))"
                    : std::string(" (given)"))
       << "\n"
       << "    B                " << r.B << " (c0^2 rho0 / gamma, gamma " << r.gamma << ")\n";
    Real rhoMax = r.rho0, pMax = 0;
    for (std::size_t i = 0; i < n; ++i) {
        rhoMax = std::max(rhoMax, r.particles.rho[i]);
        pMax = std::max(pMax, r.p[i]);
    }
    os << "    max rho, p       " << rhoMax << ", " << pMax << "\n"
       << "    memory           " << megabytes(double(n) * double(r.bytesPerParticle()))
       << " of particle state (" << r.bytesPerParticle() << " bytes per particle; the solver "
       << "needs several times more)\n\n";

    // ------------------------------------------------------------------- write
    StateInfo info;
    info.time = 0;
    info.step = 0;
    info.deltaT = 0;
    info.dimension = D;
    info.scalars = {{"dp", r.dp},
                    {"h", r.h},
                    {"Hfluid", r.Hfluid},
                    {"c0", r.c0},
                    {"B", r.B},
                    {"rho0", r.rho0},
                    {"gamma", r.gamma},
                    {"nWallLayers", double(r.nLayers)},
                    {"nWall", double(r.nWall)},
                    {"nFluid", double(r.nFluid)},
                    {"nBody", double(r.nBody)},
                    {"domainMinX", r.domain.min[0]},
                    {"domainMinY", r.domain.min[1]},
                    {"domainMinZ", D == 3 ? r.domain.min[2] : 0.0},
                    {"domainMaxX", r.domain.max[0]},
                    {"domainMaxY", r.domain.max[1]},
                    {"domainMaxZ", D == 3 ? r.domain.max[2] : 0.0}};
    info.strings = {{"program", "sphPreProcess"},
                    {"version", SPH_VERSION},
                    {"kernel", toString(cs.schemes.kernel)},
                    {"boundary", toString(cs.schemes.boundary)},
                    {"densityDiffusion", toString(cs.schemes.densityDiffusion)},
                    {"timeScheme", toString(cs.schemes.timeScheme)},
                    {"c0Mode", r.c0Auto ? "auto" : "given"}};
    // Wall patches for the forces function object: each wall entry's particles are one
    // contiguous id range (walls first, in dictionary order): "name first count ...".
    {
        // "name first count xmin ymin zmin xmax ymax zmax" per wall entry: the box's inner faces
        // let the forces function object select one face ("tank.left").
        std::ostringstream patches;
        patches.precision(17);
        std::int64_t first = 0;
        std::size_t w = 0;
        for (const auto& e : r.entries) {
            if (!e.wall) continue;
            // box tanks: the faces as the particles represent them (InitialParticles::wallBoxes)
            const Box& b = cs.preProcess->walls[w].kind == "box" ? r.wallBoxes[w] : cs.preProcess->walls[w].box;
            ++w;
            patches << e.name << ' ' << first << ' ' << e.count << ' ' << b.min[0] << ' ' << b.min[1] << ' '
                    << b.min[2] << ' ' << b.max[0] << ' ' << b.max[1] << ' ' << b.max[2] << ' ';
            first += std::int64_t(e.count);
        }
        info.strings["wallPatches"] = patches.str();
    }
    // Bodies for the forces function object: "name first count" per body entry; body particles
    // come after the fluid, each entry one contiguous id range in dictionary order.
    {
        std::ostringstream bodies;
        std::int64_t first = std::int64_t(r.nWall + r.nFluid);
        for (const auto& e : r.entries) {
            if (!e.body) continue;
            bodies << e.name << ' ' << first << ' ' << e.count << ' ';
            first += std::int64_t(e.count);
        }
        info.strings["bodyPatches"] = bodies.str();
    }

    // ---- BEGIN boundary elements and bodies (BE helper; docs/preprocessing.md, "Boundary
    // elements and bodies") ----
    // Built from the case's surfaces (geometry/CaseSurfaces.h; box tanks by
    // geometry/BoundaryElements.h) before anything is written, so a bad body surface leaves
    // the case untouched; written first: constant/boundaryElements (+ .vtp), constant/bodies.
    {
        const double dpBE = cs.preProcess->dp;
        const geometry::CaseSurfaces surfaces = geometry::buildCaseSurfaces(*cs.preProcess, D, caseDir);
        BoundaryElementSet<D> elements;
        for (const WallSpec& w : cs.preProcess->walls) {
            if (w.kind == "box") {
                const Box& b = r.wallBoxes[std::size_t(&w - cs.preProcess->walls.data())];
                Vec<D> lo, hi;
                for (int k = 0; k < D; ++k) {
                    lo[k] = b.min[k];
                    hi[k] = b.max[k];
                }
                geometry::appendBoxTankElements<D>(w.name, lo, hi, w.openFaces, dpBE, elements);
            } else if constexpr (D == 3) {
                for (const geometry::TriangleSurface& t : surfaces.walls3)
                    if (t.name == w.name) geometry::appendSurfaceElements(t, dpBE, elements);
            } else {
                for (const geometry::Polyline2D& l : surfaces.walls2)
                    if (l.name == w.name) geometry::appendPolylineElements(l, dpBE, elements);
            }
        }
        // Parts of a wall inside another wall (a floor under an obstacle) are not wetted.
        const std::size_t hiddenElements =
            geometry::removeHiddenElements<D>(elements, *cs.preProcess, surfaces, dpBE);
        std::vector<NamedBody> bodies;
        for (const BodySpec& b : cs.preProcess->bodies) {
            std::vector<BodyMassProperties> parts;
            if constexpr (D == 3) {
                for (const geometry::TriangleSurface& t : surfaces.bodies3)
                    if (t.name == b.name) parts.push_back(bodyMassProperties3(b.name, t.points, t.triangles, b.density));
            } else {
                for (const geometry::Polyline2D& l : surfaces.bodies2) {
                    if (l.name != b.name) continue;
                    if (!l.closed) throw RunError("body '" + b.name + "': its outline is not closed");
                    parts.push_back(bodyMassProperties2(b.name, l.points, b.density));
                }
            }
            if (parts.empty()) throw RunError("body '" + b.name + "': no closed surface to compute its mass from");
            bodies.push_back({b.name, combineBodyMassProperties(parts)});
        }
        const fs::path elementsFile = caseDir / "constant" / "boundaryElements";
        writeBoundaryElements<D>(elementsFile, elements);
        writeBoundaryElementsVtp<D>(caseDir / "constant" / "boundaryElements.vtp", elements);
        writeBodiesFile(caseDir / "constant" / "bodies", D, bodies);

        os << "Boundary elements (INTEGRAL)\n";
        std::vector<std::size_t> count(elements.patches.size(), 0);
        std::vector<double> area(elements.patches.size(), 0.0);
        for (std::size_t i = 0; i < elements.size(); ++i) {
            ++count[std::size_t(elements.patch[i])];
            area[std::size_t(elements.patch[i])] += elements.area[i];
        }
        for (std::size_t p = 0; p < elements.patches.size(); ++p)
            os << "    " << std::left << std::setw(16) << elements.patches[p] << std::right << std::setw(10)
               << count[p] << (D == 2 ? " segments, length " : " triangles, area ") << area[p] << "\n";
        os << "    total            " << elements.size() << " elements of at most dp = " << dpBE << " -> "
           << elementsFile.string() << " (+ .vtp)\n";
        os << "    hidden           " << hiddenElements
           << " elements inside another wall removed (by their centre)\n\n";
        if (!bodies.empty()) {
            os << "Bodies (mass properties" << (D == 2 ? " per unit depth" : "") << ", of the tessellated surface)\n";
            for (std::size_t ib = 0; ib < bodies.size(); ++ib) {
                const NamedBody& b = bodies[ib];
                const BodyMassProperties& m = b.properties;
                os << "    " << b.name << ": density " << m.density << ", " << (D == 2 ? "area " : "volume ")
                   << m.volume << ", mass " << m.mass << ", centre " << vec({m.centre[0], m.centre[1], m.centre[2]}, D);
                // Curved primitives: how far the tessellation is from the exact shape.
                const BodySpec& spec = cs.preProcess->bodies[ib];
                const double pi = 3.14159265358979323846, r = spec.radius;
                double exact = 0;
                if (spec.kind == "sphere") exact = D == 3 ? 4.0 / 3 * pi * r * r * r : pi * r * r;
                if (spec.kind == "circle") exact = pi * r * r;
                if (spec.kind == "cylinder" && D == 3) {
                    double L2 = 0;
                    for (int k = 0; k < 3; ++k) L2 += (spec.point2[k] - spec.point1[k]) * (spec.point2[k] - spec.point1[k]);
                    exact = pi * r * r * std::sqrt(L2);
                }
                if (exact > 0)
                    os << " (exact " << spec.kind << ": " << exact << ", " << std::showpos
                       << 100 * (m.volume / exact - 1) << std::noshowpos << " %)";
                os << "\n        inertia about the centre ";
                if (D == 2) {
                    os << "Izz " << m.inertia[2][2];
                } else {
                    for (int i = 0; i < 3; ++i)
                        os << (i ? " " : "") << "(" << m.inertia[i][0] << " " << m.inertia[i][1] << " "
                           << m.inertia[i][2] << ")";
                }
                os << "\n";
            }
            os << "    -> " << (caseDir / "constant" / "bodies").string() << "\n\n";
        }
    }
    // ---- END boundary elements and bodies ----

    // A 0/ folder made here is removed again if writing fails; the io functions write to a
    // temporary name and rename, so existing files are replaced whole or not at all.
    // wallNormal / wallDistance point arrays: the boundary data of the wall particles
    // (ids 0..nWall-1 come first), zero for fluid and body particles.
    std::vector<VtpPointArray> wallArrays(2);
    wallArrays[0].name = "wallNormal";
    wallArrays[0].components = 3;
    wallArrays[0].values.assign(3 * n, 0.0);
    wallArrays[1].name = "wallDistance";
    wallArrays[1].values.assign(n, 0.0);
    for (std::size_t i = 0; i < r.boundary.size(); ++i) {
        for (int k = 0; k < D; ++k) wallArrays[0].values[3 * i + k] = r.boundary.normal[i][k];
        wallArrays[1].values[i] = r.boundary.distance[i];
    }
    const fs::path boundaryFile = caseDir / "constant" / "boundaryParticles.h5";
    const bool madeZero = fs::create_directories(zero);
    try {
        writeStateFile<D>(zero / "state.h5", r.particles, info);
        writeParticlesVtp<D>(zero / "particles.vtp", r.particles, r.p, wallArrays);
        writeBoundaryParticles<D>(boundaryFile, r.boundary);
        writePvd(caseDir);
    } catch (...) {
        if (madeZero) fs::remove_all(zero, ec);
        throw;
    }
    const auto written = Clock::now();
    os << "Writing\n"
       << "    " << (zero / "state.h5").string() << "\n"
       << "    " << (zero / "particles.vtp").string() << "\n"
       << "    " << boundaryFile.string() << " (" << r.boundary.size() << " wall normals)\n"
       << "    " << pvdName(caseDir).string() << "\n\n";

    for (const std::string& w : r.notes) os << "--> sphPreProcess note: " << w << "\n";
    for (const std::string& w : warnings) os << "--> sphPreProcess warning: " << w << "\n";
    if (!warnings.empty()) os << "\n";
    struct rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    os << std::fixed << std::setprecision(3) << "ExecutionTime = " << seconds(start, Clock::now())
       << " s  (build " << seconds(start, built) << " s, write " << seconds(built, written)
       << " s)  peak memory " << megabytes(double(usage.ru_maxrss) * 1024.0) << "\n\nEnd\n";
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    const auto start = Clock::now();
    fs::path caseDir = ".";
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "-case") && i + 1 < argc) {
            caseDir = argv[++i];
        } else if (!std::strcmp(argv[i], "-help") || !std::strcmp(argv[i], "--help")) {
            std::cout << usage;
            return 0;
        } else {
            std::cerr << "sphPreProcess: unknown argument '" << argv[i]
                      << "' (usage: sphPreProcess [-case DIR])\n";
            return 1;
        }
    }
    try {
        const sph::CaseSettings cs = sph::readCase(caseDir, /*withControl*/ false, /*withPreProcess*/ true);
        if (!cs.preProcess) throw sph::RunError("system/preProcessDict was not read");
        return cs.physics.dimension == 3 ? run<3>(cs, start) : run<2>(cs, start);
    } catch (const std::exception& e) {
        std::cerr << "sphPreProcess: " << e.what() << "\n";
        return 1;
    }
}
