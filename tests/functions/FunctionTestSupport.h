#pragma once
// Particle sets built in code for the function-object tests: a hydrostatic column on a
// lattice (rho from the Tait inverse of rho0 g (H - z)) inside DBC-style box walls, and a
// reader of the written files that is independent of the library's writers.

#include "core/ParticleSet.h"
#include "functions/FunctionContext.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace sphtest {

using namespace sph;
namespace fs = std::filesystem;

constexpr double kRho0 = 1000, kGamma = 7, kG = 9.81;

inline double taitB(double H) {
    const double c0 = 10 * std::sqrt(kG * H);
    return c0 * c0 * kRho0 / kGamma;
}
inline double hydrostaticRho(double B, double depth) {
    return kRho0 * std::pow(1 + kRho0 * kG * std::max(depth, 0.0) / B, 1 / kGamma);
}

// Tank [0, L] (x) x [0, Wy] (y, 3-D only) x [0, top] (vertical), walls `layers` thick below the
// floor and outside the side faces (open top); fluid fills [0, fluidL] x [0, Wy] x [0, H]
// (H a multiple of dp: the lattice's free surface is then at H).
template <int D>
struct Tank {
    double dp = 0.02, L = 2, Wy = 0.4, top = 1, fluidL = 1, H = 0.6;
    int layers = 3;
    double hOverDp = 1.3;
    double B = 0;

    ParticleSet<D> build() {
        B = taitB(H);
        ParticleSet<D> P;
        const double h = hOverDp * dp, m = kRho0 * std::pow(dp, D);
        std::int64_t id = 0;
        const int nx0 = -layers, nx1 = int(std::lround(L / dp)) + layers;
        const int nz0 = -layers, nz1 = int(std::lround(top / dp));
        const int ny0 = D == 3 ? -layers : 0, ny1 = D == 3 ? int(std::lround(Wy / dp)) + layers : 1;
        for (int k = nz0; k < nz1; ++k)
            for (int j = ny0; j < ny1; ++j)
                for (int i = nx0; i < nx1; ++i) {
                    Vec<D> x;
                    x[0] = (i + 0.5) * dp;
                    if (D == 3) x[1] = (j + 0.5) * dp;
                    x[D - 1] = (k + 0.5) * dp;
                    const bool insideX = x[0] > 0 && x[0] < L;
                    const bool insideY = D == 2 || (x[1] > 0 && x[1] < Wy);
                    const bool aboveFloor = x[D - 1] > 0;
                    const double depth = H - x[D - 1];
                    if (insideX && insideY && aboveFloor) {
                        const bool fluid = x[0] < fluidL && x[D - 1] < H;
                        if (fluid)
                            P.push_back(x, Vec<D>::zero(), hydrostaticRho(B, depth), m, h, ParticleType::fluid, id++);
                    } else {
                        P.push_back(x, Vec<D>::zero(), hydrostaticRho(B, depth), m, h, ParticleType::wall, id++);
                    }
                }
        return P;
    }

    FunctionContext context(const fs::path& caseDir, double startTime = 0) const {
        FunctionContext c;
        c.caseDir = caseDir;
        c.dictFile = caseDir / "system" / "controlDict";
        c.dimension = D;
        c.kernel = KernelType::wendlandC2;
        c.hOverDp = hOverDp;
        c.rho0 = kRho0;
        c.gamma = kGamma;
        c.B = B > 0 ? B : taitB(H);
        c.gravity = {0, 0, 0};
        c.gravity[D - 1] = -kG;
        c.dp = dp;
        c.hasDomain = true;
        const double grow = 2 * hOverDp * dp;
        for (int k = 0; k < D; ++k) c.domainMin[k] = -grow;
        c.domainMax[0] = L + grow;
        if (D == 3) c.domainMax[1] = Wy + grow;
        c.domainMax[D - 1] = top + grow;
        c.startTime = startTime;
        return c;
    }
};

// Temporary folders, removed when the test program ends (kept if SPH_KEEP_TEST_DIRS is set).
struct TempDirs {
    std::vector<fs::path> dirs;
    ~TempDirs() {
        if (std::getenv("SPH_KEEP_TEST_DIRS")) return;
        std::error_code ec;
        for (const auto& d : dirs) fs::remove_all(d, ec);
    }
};
inline TempDirs& tempDirs() {
    static TempDirs t;
    return t;
}

// A fresh temporary folder per test.
inline fs::path freshDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("sph_functions_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    tempDirs().dirs.push_back(d);
    return d;
}

inline std::vector<std::string> readLines(const fs::path& f) {
    std::ifstream in(f);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
}

inline std::vector<std::string> tokens(const std::string& s) {
    std::istringstream in(s);
    std::vector<std::string> t;
    for (std::string w; in >> w;) t.push_back(w);
    return t;
}

// A data row of an OpenFOAM-style series: the time, then the values; a vector "(a b c)"
// becomes its three components. "nan" is NaN.
struct Row {
    double time = 0;
    std::vector<double> values;
};

inline double number(const std::string& s) {
    if (s == "nan" || s == "-nan") return std::nan("");
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size()) throw std::runtime_error("not a number: '" + s + "'");
    return v;
}

inline std::vector<Row> dataRows(const fs::path& f) {
    std::vector<Row> rows;
    for (std::string l : readLines(f)) {
        if (l.empty() || l[0] == '#') continue;
        for (char& c : l)
            if (c == '(' || c == ')') c = ' ';
        auto t = tokens(l);
        if (t.empty()) continue;
        Row r;
        r.time = number(t[0]);
        for (std::size_t i = 1; i < t.size(); ++i) r.values.push_back(number(t[i]));
        rows.push_back(r);
    }
    return rows;
}

inline std::vector<Row> csvRows(const fs::path& f, std::string* header = nullptr) {
    std::vector<Row> rows;
    auto lines = readLines(f);
    if (!lines.empty() && header) *header = lines[0];
    for (std::size_t i = 1; i < lines.size(); ++i) {
        std::string l = lines[i];
        for (char& c : l)
            if (c == ',') c = ' ';
        auto t = tokens(l);
        if (t.empty()) continue;
        Row r;
        r.time = number(t[0]);
        for (std::size_t k = 1; k < t.size(); ++k) r.values.push_back(number(t[k]));
        rows.push_back(r);
    }
    return rows;
}

inline void writeText(const fs::path& f, const std::string& text) {
    fs::create_directories(f.parent_path());
    std::ofstream(f) << text;
}

} // namespace sphtest
