// sphPostProcess: runs one function object (probes, waterHeight, surgeFront) over the stored
// time folders of a case, with the same code sphFoam runs at run time, and optionally plots
// the result (docs/postprocessing.md).
//
//   sphPostProcess [-case DIR] -func NAME [-time RANGE] [-latestTime] [-noZero]
//                  [-dict FILE] [-plot] [-plotOnly] [-reference FILE] [-referenceColumns 0,1]
#include "PlotRunner.h"

#include "core/InputError.h"
#include "functions/OfflinePostProcess.h"
#include "io/Banner.h"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <string>
#include <system_error>

namespace fs = std::filesystem;

namespace {

const char* usage =
    "Usage: sphPostProcess [-case DIR] -func NAME [-time RANGE] [-latestTime] [-noZero]\n"
    "                      [-dict FILE] [-plot] [-plotOnly] [-reference FILE] [-referenceColumns 0,1]\n"
    "  Runs the function NAME of system/controlDict (or of the YAML file given with -dict) over\n"
    "  the stored time folders (state.h5) and writes postProcessing/NAME/<first time>/.\n"
    "  -time RANGE       0.5 | 0.2:1.0 | :0.5 | 0.5: | comma-separated list of these\n"
    "  -latestTime       the latest stored time (added to -time if both are given)\n"
    "  -noZero           leave out the 0 folder\n"
    "  -dict FILE        function definitions {NAME: {type: ..., ...}} instead of controlDict\n"
    "  -plot             also write PNG plots of the series (python3 with matplotlib)\n"
    "  -plotOnly         only plot what postProcessing/NAME already holds (e.g. sphFoam's\n"
    "                    runtime samples); nothing is recomputed\n"
    "  -reference FILE   measured data to overlay on the plots (columns: time, value)\n"
    "  -referenceColumns the columns of FILE to use, counted from 0 (default 0,1)\n";

int fail(const std::string& msg) {
    std::cerr << "sphPostProcess: " << msg << "\n";
    return 1;
}

} // namespace

int main(int argc, char** argv) {
    using namespace sph;
    const auto start = std::chrono::steady_clock::now();
    OfflineRequest req;
    bool plot = false, plotOnly = false, haveTime = false, latest = false, noZero = false;
    std::string timeText, referenceFile, referenceColumns;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument("option " + a + " needs a value");
            return argv[++i];
        };
        try {
            if (a == "-case") req.caseDir = value();
            else if (a == "-func") req.function = value();
            else if (a == "-time") { timeText = value(); haveTime = true; }
            else if (a == "-latestTime") latest = true;
            else if (a == "-noZero") noZero = true;
            else if (a == "-dict") req.dictFile = value();
            else if (a == "-plot") plot = true;
            else if (a == "-plotOnly") plotOnly = plot = true;
            else if (a == "-reference") referenceFile = value();
            else if (a == "-referenceColumns") referenceColumns = value();
            else if (a == "-help" || a == "--help" || a == "-h") { std::cout << usage; return 0; }
            else throw std::invalid_argument("unknown argument '" + a + "' (see sphPostProcess -help)");
        } catch (const std::exception& e) {
            return fail(e.what());
        }
    }
    if (req.function.empty()) return fail("no -func NAME given (see sphPostProcess -help)");

    PlotRequest pr;
    try {
        if (haveTime) req.times = parseTimeSelection(timeText);
        req.times.latestTime = latest;
        req.times.noZero = noZero;
        if (!referenceColumns.empty()) pr.referenceColumns = parseColumnList(referenceColumns);
        if (!referenceColumns.empty() && referenceFile.empty())
            return fail("-referenceColumns needs -reference FILE");
        if (!referenceFile.empty()) {
            fs::path f = referenceFile;
            std::error_code ec;
            if (!f.is_absolute() && !fs::exists(f, ec)) f = req.caseDir / f;
            if (!fs::is_regular_file(f, ec)) return fail("-reference: '" + referenceFile + "' not found");
            pr.referenceFile = f;
        }
        std::error_code ec;
        if (!fs::is_directory(req.caseDir, ec)) return fail("case directory '" + req.caseDir.string() + "' not found");

        fs::path plotScript;
        if (plot) {
            plotScript = findPlotScript(argv[0]);
            if (plotScript.empty())
                return fail("-plot: scripts/plot-postprocessing.py not found (set SPH_PLOT_SCRIPT)");
        }

        // Everything that can be wrong with the input is found before anything is written.
        FunctionDefinition def;
        fs::path seriesDir;
        if (plotOnly) {
            def = findFunction(req);
            seriesDir = req.caseDir / "postProcessing" / req.function;
            if (!fs::is_directory(seriesDir, ec))
                return fail("-plotOnly: nothing to plot, " + seriesDir.string() + " does not exist");
            printBanner(std::cout, "sphPostProcess", req.caseDir);
        } else {
            def = findFunction(req);
            printBanner(std::cout, "sphPostProcess", req.caseDir);
            const OfflineResult res = runOffline(req, std::cout);
            seriesDir = res.outputDir;
            std::cout << "Wrote " << res.timesProcessed << " time(s) to " << res.outputDir.string() << ":";
            for (const auto& f : res.files) std::cout << " " << f;
            std::cout << "\n\n";
        }

        if (plot) {
            if (pr.referenceFile.empty() && def.reference) {
                const fs::path f = def.reference->file;
                pr.referenceFile = f.is_absolute() ? f : req.caseDir / f;
                pr.referenceColumns = def.reference->columns;
            }
            pr.seriesDir = seriesDir;
            pr.title = def.spec.name + " (" + def.spec.type + ")";
            std::cout << "Plotting " << seriesDir.string() << " with " << plotScript.string() << "\n";
            std::cout.flush();
            const int rc = runPlotScript(plotScript, pr);
            if (rc == 127) return fail("-plot: could not run python3 (is it on PATH?)");
            if (rc != 0) return fail("-plot: plotting failed (exit status " + std::to_string(rc) + ", see above)");
        }
    } catch (const InputError& e) {
        return fail(e.what());
    } catch (const std::exception& e) {
        return fail(e.what());
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "ExecutionTime = " << std::fixed << std::setprecision(2) << s << " s\n\nEnd\n";
    return 0;
}
