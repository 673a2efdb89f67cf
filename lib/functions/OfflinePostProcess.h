#pragma once
// sphPostProcess's work, as a library call (so tests run exactly what the program runs):
// one function from controlDict (or from a -dict file) over the stored time folders
// (state.h5), through the same FunctionObjectList as sphFoam, into
// postProcessing/<name>/<first selected time>/.

#include "functions/FunctionDictionary.h"
#include "functions/TimeSelection.h"

#include <filesystem>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph {

struct OfflineRequest {
    std::filesystem::path caseDir = ".";
    std::string function;
    TimeSelection times;                // empty = every stored time
    std::filesystem::path dictFile;     // empty: the functions of system/controlDict
};

struct OfflineResult {
    FunctionDefinition definition;
    std::filesystem::path outputDir;
    std::vector<std::string> files;
    std::size_t timesProcessed = 0;
};

// A request that cannot be served (unknown function, no time selected, ...): one line.
class PostProcessError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The function definition named in the request (controlDict or -dict), validated; throws
// InputError or PostProcessError. Writes nothing.
FunctionDefinition findFunction(const OfflineRequest& request);

// Runs it. Everything is validated (dictionaries, function, locations, time selection, the
// first state file) before anything is written; throws InputError, PostProcessError or
// RunError. Logs OpenFOAM-like to `log`.
OfflineResult runOffline(const OfflineRequest& request, std::ostream& log);

} // namespace sph
