#pragma once
// The function objects of a case (controlDict `functions`), run by sphFoam after every
// accepted time step and once at the start time, and by sphPostProcess over stored times.
//
//   FunctionObjectList<D> functions(settings.control.functions, makeFunctionContext(settings, startInfo));
//   functions.execute(time, particles);   // samples the functions that are due
//   functions.end();                      // closes the files (each sample is already flushed)
//
// Every function writes postProcessing/<name>/<startTime>/: a restarted run starts a new
// folder and continues the sampling of the previous run without a gap or a repeated time.

#include "functions/FunctionObject.h"
#include "functions/SampleSchedule.h"

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace sph {

struct FunctionListOptions {
    // false (sphFoam): honour sampleInterval, continue an earlier run's sampling, and skip
    // (with a warning) types this library does not implement.
    // true (sphPostProcess): sample at every call, start afresh, unknown types are errors.
    bool offline = false;
    std::ostream* log = nullptr;        // where the list announces itself; nullptr: std::cout
    bool quiet = false;                 // no log at all
};

// The function types implemented here (probes, waterHeight, surgeFront).
bool isImplementedFunctionType(const std::string& type);

template <int D>
class FunctionObjectList {
public:
    // Validates every function (throws InputError before anything is written), then creates
    // the output folders and files.
    FunctionObjectList(const std::vector<FunctionObjectSpec>& specs, const FunctionContext& ctx,
                       FunctionListOptions options = {});
    ~FunctionObjectList();
    FunctionObjectList(const FunctionObjectList&) = delete;
    FunctionObjectList& operator=(const FunctionObjectList&) = delete;

    // Samples every function that is due at `time`; returns how many sampled.
    std::size_t execute(double time, const ParticleSet<D>& particles);
    // Closes every file (safe to call more than once).
    void end();

    std::size_t size() const { return entries_.size(); }
    FunctionObject<D>& operator[](std::size_t i) { return *entries_[i].object; }
    const std::filesystem::path& outputDir(std::size_t i) const { return entries_[i].dir; }
    const FunctionContext& context() const { return ctx_; }

    // Logs the functions, their sampling and folders (once; execute() calls it first).
    void announce();

private:
    struct Entry;

    FunctionContext ctx_;
    FunctionListOptions options_;
    std::vector<Entry> entries_;
    std::vector<std::string> skipped_;
    bool announced_ = false;
};

template <int D>
struct FunctionObjectList<D>::Entry {
    std::unique_ptr<FunctionObject<D>> object;
    std::filesystem::path dir;
    SampleSchedule schedule;
};

// The output folder of a function: <case>/postProcessing/<name>/<time name of startTime>.
std::filesystem::path functionOutputDir(const FunctionContext& ctx, const std::string& name);

} // namespace sph
