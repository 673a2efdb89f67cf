#include "PlotRunner.h"

#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <type_traits>
#include <spawn.h>
#include <sys/wait.h>
#include <system_error>
#include <unistd.h>

extern char** environ;

namespace sph {

namespace fs = std::filesystem;

fs::path findPlotScript(const char* argv0) {
    const char* name = "plot-postprocessing.py";
    std::error_code ec;
    if (const char* env = std::getenv("SPH_PLOT_SCRIPT"); env && *env) return env;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec && argv0) exe = fs::absolute(argv0, ec);
    if (!exe.empty()) {
        const fs::path bin = exe.parent_path();
        for (const fs::path& c : {bin / ".." / ".." / "scripts" / name, bin / ".." / "scripts" / name,
                                  bin / ".." / "share" / "sphSuite" / "scripts" / name})
            if (fs::is_regular_file(c, ec)) return fs::weakly_canonical(c, ec);
    }
#ifdef SPH_SOURCE_DIR
    const fs::path src = fs::path(SPH_SOURCE_DIR) / "scripts" / name;
    if (fs::is_regular_file(src, ec)) return src;
#endif
    return {};
}

int runPlotScript(const fs::path& script, const PlotRequest& r) {
    std::vector<std::string> args = {"python3", script.string()};
    if (r.cases.empty()) {
        args.push_back(r.seriesDir.string());
    } else {
        for (const auto& [label, dir] : r.cases) args.insert(args.end(), {"--case", label, dir.string()});
        args.insert(args.end(), {"--out", r.outDir.string()});
        if (!r.png) args.push_back("--no-png");
    }
    args.insert(args.end(), {"--title", r.title});
    if (!r.referenceFile.empty()) {
        const auto& ref = r.reference;
        auto joined = [](const auto& v) {
            std::string s;
            for (const auto& x : v) {
                if (!s.empty()) s += ',';
                if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::string>) s += x;
                else s += std::to_string(x);
            }
            return s;
        };
        std::vector<int> cols{ref.timeColumn};
        cols.insert(cols.end(), ref.columns.begin(), ref.columns.end());
        args.insert(args.end(), {"--reference", r.referenceFile.string(), "--columns", joined(cols)});
        if (!ref.series.empty()) args.insert(args.end(), {"--series", joined(ref.series)});
        if (!ref.labels.empty()) args.insert(args.end(), {"--labels", joined(ref.labels)});
        if (!ref.field.empty()) args.insert(args.end(), {"--field", ref.field});
        if (ref.window.size() == 2) {
            std::ostringstream w;
            w << std::setprecision(17) << ref.window[0] << ':' << ref.window[1];
            args.insert(args.end(), {"--window", w.str()});
        }
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawnp(&pid, "python3", nullptr, nullptr, argv.data(), environ) != 0) return 127;
    int status = 0;
    if (waitpid(pid, &status, 0) < 0) return 127;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

} // namespace sph
