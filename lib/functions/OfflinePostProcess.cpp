#include "functions/OfflinePostProcess.h"

#include "core/InputError.h"
#include "functions/FunctionObjectList.h"
#include "io/CaseDictionaries.h"
#include "io/StateFile.h"
#include "io/TimeFolders.h"

#include <ostream>
#include <system_error>

namespace sph {

namespace fs = std::filesystem;

namespace {

fs::path resolveDict(const OfflineRequest& r) {
    if (r.dictFile.empty() || r.dictFile.is_absolute()) return r.dictFile;
    std::error_code ec;
    if (fs::exists(r.dictFile, ec)) return r.dictFile;
    return r.caseDir / r.dictFile;
}

std::vector<TimeFolder> storedTimes(const fs::path& caseDir) {
    std::vector<TimeFolder> out;
    std::error_code ec;
    for (const auto& f : listTimeFolders(caseDir))
        if (fs::is_regular_file(f.path / "state.h5", ec)) out.push_back(f);
    return out;
}

template <int D>
OfflineResult run(const OfflineRequest& r, const CaseSettings& cs, const FunctionDefinition& def,
                  const std::vector<TimeFolder>& times, const fs::path& dictFile, std::ostream& log) {
    ParticleSet<D> P;
    StateInfo info;
    readStateFile<D>(times.front().path / "state.h5", P, info);
    FunctionContext ctx = makeFunctionContext(cs, info);
    ctx.dictFile = dictFile;
    ctx.startTime = times.front().time;

    FunctionListOptions opt;
    opt.offline = true;
    opt.log = &log;
    FunctionObjectList<D> list({def.spec}, ctx, opt);

    OfflineResult res;
    res.definition = def;
    res.outputDir = list.outputDir(0);
    res.files = list[0].files();
    list.announce();
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (i > 0) readStateFile<D>(times[i].path / "state.h5", P, info);
        log << "Time = " << times[i].path.filename().string() << "\n";
        list.execute(times[i].time, P);
        log << "    " << def.spec.name << ": " << list[0].lastSummary() << "\n\n";
        ++res.timesProcessed;
    }
    list.end();
    return res;
}

} // namespace

FunctionDefinition findFunction(const OfflineRequest& r) {
    if (r.function.empty()) throw PostProcessError("no function given (-func NAME)");
    std::vector<FunctionDefinition> defs;
    std::string where;
    if (r.dictFile.empty()) {
        const CaseSettings cs = readCase(r.caseDir, true, false);
        for (const auto& s : cs.control.functions) defs.push_back({s});
        where = (r.caseDir / "system" / "controlDict").string();
    } else {
        const PhysicalProperties pp = readPhysicalProperties(r.caseDir / "constant" / "physicalProperties");
        const fs::path dict = resolveDict(r);
        defs = readFunctionDict(dict, pp.dimension, r.caseDir);
        where = dict.string();
    }
    std::string known;
    for (const auto& d : defs) {
        if (d.spec.name == r.function) {
            if (!isImplementedFunctionType(d.spec.type))
                throw PostProcessError("function '" + r.function + "' has type '" + d.spec.type +
                                       "', which sphPostProcess does not implement yet (available: probes, "
                                       "waterHeight, surgeFront, forces)");
            return d;
        }
        known += (known.empty() ? "" : ", ") + d.spec.name;
    }
    throw PostProcessError("unknown function '" + r.function + "' (functions in " + where + ": " +
                           (known.empty() ? "none" : known) + ")");
}

OfflineResult runOffline(const OfflineRequest& r, std::ostream& log) {
    const FunctionDefinition def = findFunction(r);
    const CaseSettings cs = readCase(r.caseDir, r.dictFile.empty(), false);
    const fs::path dictFile = r.dictFile.empty() ? r.caseDir / "system" / "controlDict" : resolveDict(r);

    const auto all = storedTimes(r.caseDir);
    if (all.empty())
        throw PostProcessError("no time folder with state.h5 in " + r.caseDir.string() +
                               " (run sphPreProcess and sphFoam with writeFormat hdf5 first)");
    const auto times = selectTimes(all, r.times);
    if (times.empty()) {
        std::string list;
        for (const auto& t : all) {
            if (!list.empty()) list += ' ';
            list += t.path.filename().string();
        }
        throw PostProcessError("no stored time selected (times with state.h5: " + list + ")");
    }
    const int dim = stateFileDimension(times.front().path / "state.h5");
    if (dim != cs.physics.dimension)
        throw InputError((r.caseDir / "constant" / "physicalProperties").string(), 0, "dimension",
                         "dimension " + std::to_string(cs.physics.dimension) + " but " +
                             (times.front().path / "state.h5").string() + " holds a " + std::to_string(dim) +
                             "-D state");
    log << "Function " << def.spec.name << " (" << def.spec.type << ") over " << times.size()
        << " time(s) " << times.front().path.filename().string() << " .. " << times.back().path.filename().string()
        << "\n\n";
    if (dim == 2) return run<2>(r, cs, def, times, dictFile, log);
    return run<3>(r, cs, def, times, dictFile, log);
}

} // namespace sph
