#pragma once
// A runtime function object (controlDict `functions`): validated when constructed, then
// open() creates its files under postProcessing/<name>/<startTime>/ and sample() appends one
// row per sampled time. The same objects run inside sphFoam and inside sphPostProcess.

#include "core/Settings.h"
#include "functions/SampleInput.h"

#include <filesystem>
#include <string>
#include <vector>

namespace sph {

template <int D>
class FunctionObject {
public:
    explicit FunctionObject(const FunctionObjectSpec& spec) : spec_(spec) {}
    virtual ~FunctionObject() = default;

    const std::string& name() const { return spec_.name; }
    const std::string& type() const { return spec_.type; }
    const FunctionObjectSpec& spec() const { return spec_; }

    // Creates `dir` and the function's files in it, with their headers.
    virtual void open(const std::filesystem::path& dir) = 0;
    // Computes the function at `time` and appends one row to each file.
    virtual void sample(double time, SampleInput<D>& in) = 0;
    virtual void close() = 0;

    // The files written (names inside the output folder); the first is the one whose time
    // column tells a restarted run where the previous run stopped.
    virtual std::vector<std::string> files() const = 0;
    // One line for the log: what it samples.
    virtual std::string describe() const = 0;
    // The last sampled values, for the log ("hB = 0.5 0.31").
    virtual std::string lastSummary() const = 0;

private:
    FunctionObjectSpec spec_;
};

} // namespace sph
