#include "functions/FunctionObjectList.h"

#include "core/InputError.h"
#include "functions/Forces.h"
#include "functions/Locations.h"
#include "functions/Probes.h"
#include "functions/SampleSchedule.h"
#include "functions/SurgeFront.h"
#include "functions/WaterHeight.h"
#include "io/TimeFolders.h"

#include <iomanip>
#include <iostream>

namespace sph {

namespace fs = std::filesystem;

bool isImplementedFunctionType(const std::string& type) {
    return type == "probes" || type == "waterHeight" || type == "surgeFront" || type == "forces";
}

fs::path functionOutputDir(const FunctionContext& ctx, const std::string& name) {
    return ctx.caseDir / "postProcessing" / name / timeName(ctx.startTime);
}

template <int D>
FunctionObjectList<D>::FunctionObjectList(const std::vector<FunctionObjectSpec>& specs,
                                          const FunctionContext& ctx, FunctionListOptions options)
    : ctx_(ctx), options_(options) {
    // 1. validate and build everything (nothing written yet)
    for (const auto& s : specs) {
        std::unique_ptr<FunctionObject<D>> f;
        if (s.type == "probes") f = std::make_unique<Probes<D>>(s, ctx_);
        else if (s.type == "waterHeight") f = std::make_unique<WaterHeight<D>>(s, ctx_);
        else if (s.type == "surgeFront") f = std::make_unique<SurgeFront<D>>(s, ctx_);
        else if (s.type == "forces") f = std::make_unique<Forces<D>>(s, ctx_);
        if (!f) {
            if (!options_.offline) {
                skipped_.push_back(s.name + " (" + s.type + ")");
                continue;
            }
            throw InputError(ctx_.dictFile.string(), s.line, functionKey(ctx_, s, "type"),
                             "function type '" + s.type +
                                 "' is not available in this version (available: probes, waterHeight, surgeFront, forces)");
        }
        Entry e;
        e.dir = functionOutputDir(ctx_, s.name);
        std::optional<double> last;
        if (!options_.offline)
            last = previousSampleTime(e.dir.parent_path(), f->files().front(), ctx_.startTime);
        e.schedule = SampleSchedule(options_.offline ? 0.0 : s.sampleInterval, last);
        e.object = std::move(f);
        entries_.push_back(std::move(e));
    }
    // 2. create the folders and files
    for (auto& e : entries_) e.object->open(e.dir);
}

template <int D>
FunctionObjectList<D>::~FunctionObjectList() {
    end();
}

template <int D>
void FunctionObjectList<D>::announce() {
    if (announced_) return;
    announced_ = true;
    if (options_.quiet || (entries_.empty() && skipped_.empty())) return;
    std::ostream& os = options_.log ? *options_.log : std::cout;
    os << "Function objects\n";
    for (const auto& e : entries_) {
        const auto& s = e.object->spec();
        os << "    " << std::left << std::setw(16) << s.name << std::right << e.object->describe();
        if (!options_.offline)
            os << ", sampleInterval " << (s.sampleInterval > 0 ? formatNumber(s.sampleInterval, 6) + " s" : "0 (every step)");
        os << " -> " << fs::relative(e.dir, ctx_.caseDir).string() << "\n";
        if (!options_.offline && e.schedule.last())
            os << "    " << std::setw(16) << "" << "continues the previous run's samples (last at "
               << formatSampleTime(*e.schedule.last()) << ")\n";
    }
    for (const auto& s : skipped_)
        os << "--> function " << s << " is not available in this version: skipped\n";
    os << "\n";
}

template <int D>
std::size_t FunctionObjectList<D>::execute(double time, const ParticleSet<D>& particles) {
    announce();
    std::size_t n = 0;
    std::optional<SampleInput<D>> input;   // grids built once, on first use
    for (auto& e : entries_) {
        if (!e.schedule.due(time)) continue;
        if (!input) input.emplace(particles, ctx_);
        e.object->sample(time, *input);
        e.schedule.taken(time);
        ++n;
    }
    return n;
}

template <int D>
void FunctionObjectList<D>::end() {
    for (auto& e : entries_)
        if (e.object) e.object->close();
}

template class FunctionObjectList<2>;
template class FunctionObjectList<3>;

} // namespace sph
