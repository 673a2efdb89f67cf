// sphPreProcess: builds the initial particles of a case from system/preProcessDict,
// constant/physicalProperties and system/sphSchemes, and writes 0/state.h5, 0/particles.vtp
// and <case>.pvd. Usage: sphPreProcess [-case DIR]
//
// Everything is read, validated and built before anything is written: on bad input the case
// directory is left untouched and one line "sphPreProcess: <message>" goes to stderr.

#include "core/InputError.h"
#include "geometry/InitialParticles.h"
#include "io/Banner.h"
#include "io/CaseDictionaries.h"
#include "io/StateFile.h"
#include "io/TimeFolders.h"
#include "io/VtpWriter.h"

#include <chrono>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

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
        os << "    " << (e.wall ? "wall  " : "fluid ") << std::left << std::setw(14) << e.name
           << std::right << std::setw(10) << e.count << " particles  (" << e.kind;
        if (e.alreadyFilled) os << ", " << e.alreadyFilled << " points filled by earlier entries";
        if (e.clipped) os << ", " << e.clipped << " points in walls or outside";
        os << ")\n";
    }
    const std::size_t n = r.particles.size();
    os << "    walls            " << r.nWall << "\n"
       << "    fluid            " << r.nFluid << "\n"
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
            const Box& b = cs.preProcess->walls[w++].box;
            patches << e.name << ' ' << first << ' ' << e.count << ' ' << b.min[0] << ' ' << b.min[1] << ' '
                    << b.min[2] << ' ' << b.max[0] << ' ' << b.max[1] << ' ' << b.max[2] << ' ';
            first += std::int64_t(e.count);
        }
        info.strings["wallPatches"] = patches.str();
    }

    // A 0/ folder made here is removed again if writing fails; the io functions write to a
    // temporary name and rename, so existing files are replaced whole or not at all.
    const bool madeZero = fs::create_directories(zero);
    try {
        writeStateFile<D>(zero / "state.h5", r.particles, info);
        writeParticlesVtp<D>(zero / "particles.vtp", r.particles, r.p);
        writePvd(caseDir);
    } catch (...) {
        if (madeZero) fs::remove_all(zero, ec);
        throw;
    }
    const auto written = Clock::now();
    os << "Writing\n"
       << "    " << (zero / "state.h5").string() << "\n"
       << "    " << (zero / "particles.vtp").string() << "\n"
       << "    " << pvdName(caseDir).string() << "\n\n";

    for (const std::string& w : warnings) os << "--> sphPreProcess warning: " << w << "\n";
    if (!warnings.empty()) os << "\n";
    os << std::fixed << std::setprecision(3) << "ExecutionTime = " << seconds(start, Clock::now())
       << " s  (build " << seconds(start, built) << " s, write " << seconds(built, written)
       << " s)\n\nEnd\n";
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
