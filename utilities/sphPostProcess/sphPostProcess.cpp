// sphPostProcess: runs one function object (probes, waterHeight, surgeFront, forces) over the
// stored time folders of a case, with the same code sphFoam runs at run time, and optionally
// plots the result against the function's `reference` (docs/postprocessing.md). -compare
// overlays the same function of several cases.
//
//   sphPostProcess [-case DIR] -func NAME [-time RANGE] [-latestTime] [-noZero]
//                  [-dict FILE] [-plot] [-plotOnly] [-reference FILE] [-referenceColumns 0,1]
//   sphPostProcess -compare CASE1 CASE2 ... -func NAME [-plot] [-out DIR] [-dict FILE] ...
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
    "       sphPostProcess -compare CASE1 CASE2 ... -func NAME [-plot] [-out DIR] [-dict FILE]\n"
    "  Runs the function NAME of system/controlDict (or of the YAML file given with -dict) over\n"
    "  the stored time folders (state.h5) and writes postProcessing/NAME/<first time>/.\n"
    "  -time RANGE       0.5 | 0.2:1.0 | :0.5 | 0.5: | comma-separated list of these\n"
    "  -latestTime       the latest stored time (added to -time if both are given)\n"
    "  -noZero           leave out the 0 folder\n"
    "  -dict FILE        function definitions {NAME: {type: ..., ...}} instead of controlDict\n"
    "  -plot             also write PNG plots of the series (python3 with matplotlib), with the\n"
    "                    function's `reference` overlaid and compared (<file>-reference.png/.csv)\n"
    "  -plotOnly         only plot what postProcessing/NAME already holds (e.g. sphFoam's\n"
    "                    runtime samples); nothing is recomputed\n"
    "  -reference FILE   measured data to overlay on the plots instead of the function's\n"
    "                    `reference` (columns: time, value)\n"
    "  -referenceColumns the columns of FILE to use, counted from 0 (default 0,1)\n"
    "  -compare CASES    the same function of several cases (what their postProcessing/NAME\n"
    "                    holds; computed first where missing), joined per probe or location into\n"
    "                    DIR/<file>_<probe>.csv, and with -plot .png, one line per case\n"
    "  -out DIR          where -compare writes (default compare/NAME)\n";

int fail(const std::string& msg) {
    std::cerr << "sphPostProcess: " << msg << "\n";
    return 1;
}

// A legend label per case: the folder name, or the path as given where two names clash.
std::vector<std::string> caseLabels(const std::vector<fs::path>& cases) {
    std::vector<std::string> out;
    for (const auto& c : cases) {
        fs::path n = c.lexically_normal();
        if (n.filename().empty()) n = n.parent_path();
        out.push_back(n.filename().string() == "." || n.empty() ? fs::absolute(c).filename().string()
                                                                : n.filename().string());
    }
    for (std::size_t i = 0; i < out.size(); ++i)
        for (std::size_t j = i + 1; j < out.size(); ++j)
            if (out[i] == out[j]) {
                for (std::size_t k = 0; k < out.size(); ++k) out[k] = cases[k].lexically_normal().string();
                return out;
            }
    return out;
}

void useReference(sph::PlotRequest& pr, const sph::FunctionObjectSpec& spec, const fs::path& caseDir) {
    if (!pr.referenceFile.empty() || spec.reference.file.empty()) return;
    const fs::path f = spec.reference.file;
    pr.referenceFile = f.is_absolute() ? f : caseDir / f;
    pr.reference = spec.reference;
}

} // namespace

int main(int argc, char** argv) {
    using namespace sph;
    const auto start = std::chrono::steady_clock::now();
    OfflineRequest req;
    bool plot = false, plotOnly = false, haveTime = false, latest = false, noZero = false, haveCase = false;
    std::string timeText, referenceFile, referenceColumns;
    std::vector<fs::path> compare;
    fs::path outDir;
    bool compareMode = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument("option " + a + " needs a value");
            return argv[++i];
        };
        try {
            if (a == "-case") { req.caseDir = value(); haveCase = true; }
            else if (a == "-func") req.function = value();
            else if (a == "-time") { timeText = value(); haveTime = true; }
            else if (a == "-latestTime") latest = true;
            else if (a == "-noZero") noZero = true;
            else if (a == "-dict") req.dictFile = value();
            else if (a == "-plot") plot = true;
            else if (a == "-plotOnly") plotOnly = plot = true;
            else if (a == "-reference") referenceFile = value();
            else if (a == "-referenceColumns") referenceColumns = value();
            else if (a == "-compare") {
                compareMode = true;
                while (i + 1 < argc && argv[i + 1][0] != '-') compare.emplace_back(argv[++i]);
            }
            else if (a == "-out") outDir = value();
            else if (a == "-help" || a == "--help" || a == "-h") { std::cout << usage; return 0; }
            else throw std::invalid_argument("unknown argument '" + a + "' (see sphPostProcess -help)");
        } catch (const std::exception& e) {
            return fail(e.what());
        }
    }
    if (req.function.empty()) return fail("no -func NAME given (see sphPostProcess -help)");
    if (compareMode && compare.size() < 2)
        return fail("-compare needs at least two case folders (-compare caseA caseB ...)");
    if (compareMode && (haveCase || plotOnly))
        return fail("-compare takes the cases itself; -case and -plotOnly do not apply");
    if (!compareMode && !outDir.empty()) return fail("-out applies to -compare only");

    PlotRequest pr;
    try {
        if (haveTime) req.times = parseTimeSelection(timeText);
        req.times.latestTime = latest;
        req.times.noZero = noZero;
        if (!referenceColumns.empty() && referenceFile.empty())
            return fail("-referenceColumns needs -reference FILE");
        if (!referenceFile.empty()) {
            const std::vector<int> cols = parseColumnList(referenceColumns.empty() ? "0,1" : referenceColumns);
            pr.reference.timeColumn = cols[0];
            pr.reference.columns.assign(cols.begin() + 1, cols.end());
            pr.reference.series.assign(pr.reference.columns.size(), -1);   // the first panel
            fs::path f = referenceFile;
            std::error_code ec;
            if (!f.is_absolute() && !fs::exists(f, ec) && !compareMode) f = req.caseDir / f;
            if (!fs::is_regular_file(f, ec)) return fail("-reference: '" + referenceFile + "' not found");
            pr.referenceFile = f;
        }
        std::error_code ec;
        if (!compareMode && !fs::is_directory(req.caseDir, ec))
            return fail("case directory '" + req.caseDir.string() + "' not found");
        for (const auto& c : compare)
            if (!fs::is_directory(c, ec)) return fail("-compare: case directory '" + c.string() + "' not found");

        fs::path plotScript;
        if (plot || compareMode) {
            plotScript = findPlotScript(argv[0]);
            if (plotScript.empty())
                return fail("scripts/plot-postprocessing.py not found (set SPH_PLOT_SCRIPT)");
        }

        if (compareMode) {
            // Every case's definition is validated before anything is computed or written.
            std::vector<OfflineRequest> reqs;
            std::vector<FunctionDefinition> defs;
            for (const auto& c : compare) {
                OfflineRequest r = req;
                r.caseDir = c;
                defs.push_back(findFunction(r));
                if (defs.back().spec.type != defs.front().spec.type)
                    return fail("-compare: function '" + req.function + "' is a " + defs.back().spec.type + " in " +
                                c.string() + " but a " + defs.front().spec.type + " in " + compare.front().string());
                reqs.push_back(r);
            }
            printBanner(std::cout, "sphPostProcess", compare.front());
            const auto labels = caseLabels(compare);
            for (std::size_t k = 0; k < compare.size(); ++k) {
                const fs::path dir = compare[k] / "postProcessing" / req.function;
                if (!fs::is_directory(dir, ec)) {
                    std::cout << compare[k].string() << ": no " << dir.string() << ", computing it\n";
                    const OfflineResult res = runOffline(reqs[k], std::cout);
                    std::cout << "Wrote " << res.timesProcessed << " time(s) to " << res.outputDir.string() << "\n\n";
                }
                pr.cases.emplace_back(labels[k], dir);
                useReference(pr, defs[k].spec, compare[k]);
            }
            pr.outDir = outDir.empty() ? fs::path("compare") / req.function : outDir;
            pr.png = plot;
            pr.title = req.function + " (" + defs.front().spec.type + ")";
            std::cout << "Comparing " << compare.size() << " cases into " << pr.outDir.string() << "\n";
            std::cout.flush();
            const int rc = runPlotScript(plotScript, pr);
            if (rc == 127) return fail("-compare: could not run python3 (is it on PATH?)");
            if (rc != 0) return fail("-compare: failed (exit status " + std::to_string(rc) + ", see above)");
        } else {
            // Everything that can be wrong with the input is found before anything is written.
            FunctionDefinition def = findFunction(req);
            fs::path seriesDir;
            if (plotOnly) {
                seriesDir = req.caseDir / "postProcessing" / req.function;
                if (!fs::is_directory(seriesDir, ec))
                    return fail("-plotOnly: nothing to plot, " + seriesDir.string() + " does not exist");
                printBanner(std::cout, "sphPostProcess", req.caseDir);
            } else {
                printBanner(std::cout, "sphPostProcess", req.caseDir);
                const OfflineResult res = runOffline(req, std::cout);
                seriesDir = res.outputDir;
                std::cout << "Wrote " << res.timesProcessed << " time(s) to " << res.outputDir.string() << ":";
                for (const auto& f : res.files) std::cout << " " << f;
                std::cout << "\n\n";
            }
            if (plot) {
                useReference(pr, def.spec, req.caseDir);
                pr.seriesDir = seriesDir;
                pr.title = def.spec.name + " (" + def.spec.type + ")";
                std::cout << "Plotting " << seriesDir.string() << " with " << plotScript.string() << "\n";
                std::cout.flush();
                const int rc = runPlotScript(plotScript, pr);
                if (rc == 127) return fail("-plot: could not run python3 (is it on PATH?)");
                if (rc != 0) return fail("-plot: plotting failed (exit status " + std::to_string(rc) + ", see above)");
            }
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
