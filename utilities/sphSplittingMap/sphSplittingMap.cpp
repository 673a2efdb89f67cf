// sphSplittingMap: tabulates the non-dimensional global density error E*(eps, alpha) and the
// mass ratio m_min/m_max of the optimal splitting (adaptivity/SplittingWeights.h) over
// eps, alpha in [0.3, 0.9] step 0.05, for one stencil or all of them.
//
//   sphSplittingMap [-stencil NAME] [-out DIR] [-cells N] [-minRatio R] [-noPlot]
//
// Writes DIR/splitting-NAME.csv (eps, alpha, Estar, mass_ratio, lambda_0..) and
// DIR/splitting-defaults.csv (per stencil: the (eps, alpha) of minimum E* among the points with
// m_min/m_max >= R, default 0.1), DIR/splitting-profile.csv (per stencil and alpha: the eps of
// minimum E* with m_min/m_max >= R), and, if python3 with matplotlib is available, PNG heat maps via
// scripts/plot-splitting-map.py.

#include "adaptivity/SplittingStencil.h"
#include "adaptivity/SplittingWeights.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#ifndef SPH_SOURCE_DIR
#define SPH_SOURCE_DIR "."
#endif

using namespace sph;

namespace {

void usage() {
    std::cerr << "usage: sphSplittingMap [-stencil NAME] [-out DIR] [-cells N] [-minRatio R] [-noPlot]\n"
                 "  NAME: square, hexagonal, cube, icosahedron, dodecahedron (default: all)\n";
}

} // namespace

int main(int argc, char** argv) {
    std::vector<std::string> names;
    std::string out = ".";
    int cells = 0;
    double minRatio = 0.1;
    bool plot = true;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) {
                usage();
                std::exit(1);
            }
            return argv[++i];
        };
        if (a == "-stencil") names.push_back(next());
        else if (a == "-out") out = next();
        else if (a == "-cells") cells = std::stoi(next());
        else if (a == "-minRatio") minRatio = std::stod(next());
        else if (a == "-noPlot") plot = false;
        else if (a == "-help" || a == "-h") {
            usage();
            return 0;
        } else {
            std::cerr << "sphSplittingMap: unknown option " << a << "\n";
            usage();
            return 1;
        }
    }
    if (names.empty()) names = splittingStencilNames();
    for (const auto& name : names) {
        try {
            (void)makeSplittingStencil(name);
        } catch (const std::exception& e) {
            std::cerr << "sphSplittingMap: " << e.what() << "\n";
            return 1;
        }
    }
    std::filesystem::create_directories(out);

    std::ofstream def(out + "/splitting-defaults.csv");
    def << "stencil,daughters,eps,alpha,Estar,mass_ratio,lambda_centre,lambda_min,lambda_max\n";
    std::ofstream prof(out + "/splitting-profile.csv");
    prof << "stencil,alpha,eps,Estar,mass_ratio\n";
    std::vector<std::string> profileLines;
    std::printf("%-13s %3s %5s %5s %11s %10s   (min E* with m_min/m_max >= %.2f)\n", "stencil", "M", "eps",
                "alpha", "E*", "mmin/mmax", minRatio);
    for (const auto& name : names) {
        SplittingStencil s;
        try {
            s = makeSplittingStencil(name);
        } catch (const std::exception& e) {
            std::cerr << "sphSplittingMap: " << e.what() << "\n";
            return 1;
        }
        std::ofstream csv(out + "/splitting-" + s.name + ".csv");
        csv << "eps,alpha,Estar,mass_ratio";
        for (int k = 0; k < s.size(); ++k) csv << ",lambda_" << k;
        csv << "\n";
        bool found = false;
        double bestE = 0, bestEps = 0, bestAlpha = 0;
        SplittingWeights best;
        std::vector<double> profE(13, -1), profEps(13, 0), profRatio(13, 0);
        for (int i = 0; i <= 12; ++i) {
            const double eps = 0.3 + 0.05 * i;
            for (int j = 0; j <= 12; ++j) {
                const double alpha = 0.3 + 0.05 * j;
                const SplittingWeights w = computeSplittingWeights(s, eps, alpha, cells);
                if (w.massRatio >= minRatio && (profE[j] < 0 || w.Estar < profE[j])) {
                    profE[j] = w.Estar;
                    profEps[j] = eps;
                    profRatio[j] = w.massRatio;
                }
                char buf[128];
                std::snprintf(buf, sizeof buf, "%.2f,%.2f,%.8e,%.6f", eps, alpha, w.Estar, w.massRatio);
                csv << buf;
                for (double l : w.lambda) {
                    std::snprintf(buf, sizeof buf, ",%.10f", l);
                    csv << buf;
                }
                csv << "\n";
                if (w.massRatio >= minRatio && (!found || w.Estar < bestE)) {
                    found = true;
                    bestE = w.Estar;
                    bestEps = eps;
                    bestAlpha = alpha;
                    best = w;
                }
            }
        }
        std::string line = s.name;
        line.resize(13, ' ');
        for (int j = 0; j <= 12; ++j) {
            char buf[128];
            if (profE[j] >= 0) {
                std::snprintf(buf, sizeof buf, "%s,%.2f,%.2f,%.6e,%.4f\n", s.name.c_str(), 0.3 + 0.05 * j, profEps[j],
                              profE[j], profRatio[j]);
                prof << buf;
                std::snprintf(buf, sizeof buf, " %8.1e", profE[j]);
            } else {
                std::snprintf(buf, sizeof buf, " %8s", "-");
            }
            line += buf;
        }
        profileLines.push_back(line);
        if (found) {
            double lmin = best.lambda[0], lmax = best.lambda[0];
            for (double l : best.lambda) {
                lmin = std::min(lmin, l);
                lmax = std::max(lmax, l);
            }
            const double lc = s.hasCentre() ? best.lambda[0] : 0.0;
            char buf[256];
            std::snprintf(buf, sizeof buf, "%s,%d,%.2f,%.2f,%.6e,%.4f,%.6f,%.6f,%.6f\n", s.name.c_str(), s.size(),
                          bestEps, bestAlpha, bestE, best.massRatio, lc, lmin, lmax);
            def << buf;
            std::printf("%-13s %3d %5.2f %5.2f %11.4e %10.4f\n", s.name.c_str(), s.size(), bestEps, bestAlpha, bestE,
                        best.massRatio);
        } else {
            std::printf("%-13s %3d   (no point with m_min/m_max >= %.2f)\n", s.name.c_str(), s.size(), minRatio);
        }
        std::fflush(stdout);
    }
    def.close();
    prof.close();
    std::printf("\nmin over eps of E* (m_min/m_max >= %.2f) per alpha:\n%-13s", minRatio, "alpha");
    for (int j = 0; j <= 12; ++j) std::printf(" %8.2f", 0.3 + 0.05 * j);
    std::printf("\n");
    for (const auto& l : profileLines) std::printf("%s\n", l.c_str());

    std::fflush(stdout);
    if (plot && std::system("python3 -c 'import matplotlib' >/dev/null 2>&1") == 0) {
        std::string script = SPH_SOURCE_DIR "/scripts/plot-splitting-map.py";
        if (!std::filesystem::exists(script)) {
            std::cerr << "sphSplittingMap: " << script << " not found, no plots\n";
            return 0;
        }
        const std::string cmd = "python3 '" + script + "' '" + out + "'";
        if (std::system(cmd.c_str()) != 0) std::cerr << "sphSplittingMap: plotting failed (CSV tables are written)\n";
    }
    return 0;
}
