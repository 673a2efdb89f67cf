#pragma once
// -plot: runs scripts/plot-postprocessing.py (matplotlib) with the python3 on PATH.

#include <filesystem>
#include <string>
#include <vector>

namespace sph {

struct PlotRequest {
    std::filesystem::path seriesDir;      // postProcessing/<name>/<time> or postProcessing/<name>
    std::string title;
    std::filesystem::path referenceFile;  // empty: none
    std::vector<int> referenceColumns{0, 1};
};

// The script: $SPH_PLOT_SCRIPT, else scripts/ beside the build tree or install, else the
// source tree. Empty if not found.
std::filesystem::path findPlotScript(const char* argv0);

// Runs the script; returns its exit status (127: python3 could not be started).
int runPlotScript(const std::filesystem::path& script, const PlotRequest& request);

} // namespace sph
