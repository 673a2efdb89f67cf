#pragma once
// -plot and -compare: run scripts/plot-postprocessing.py (matplotlib) with the python3 on PATH.

#include "core/Settings.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sph {

struct PlotRequest {
    std::filesystem::path seriesDir;      // postProcessing/<name>/<time> or postProcessing/<name>
    std::string title;
    std::filesystem::path referenceFile;  // empty: none (resolved: the case's file, or -reference)
    FunctionObjectSpec::Reference reference;   // its columns (file ignored: referenceFile)
    // -compare: (label, postProcessing/<name> of the case) per case, into outDir
    std::vector<std::pair<std::string, std::filesystem::path>> cases;
    std::filesystem::path outDir;
    bool png = true;                      // false: -compare without -plot writes the csv only
};

// The script: $SPH_PLOT_SCRIPT, else scripts/ beside the build tree or install, else the
// source tree. Empty if not found.
std::filesystem::path findPlotScript(const char* argv0);

// Runs the script; returns its exit status (127: python3 could not be started).
int runPlotScript(const std::filesystem::path& script, const PlotRequest& request);

} // namespace sph
