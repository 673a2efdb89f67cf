#pragma once
// sphPostProcess -dict FILE: function definitions outside controlDict, a YAML mapping
//   NAME: {type: probes|waterHeight|surgeFront|forces, ...same keys as controlDict functions...}
// (a top-level `functions:` mapping, as in controlDict, is accepted as well). Validated like
// controlDict: unknown keys, wrong types and bad values are errors naming file, line and key.
// `reference` (optional, as in controlDict) names measured data to overlay on the plots; it is
// read by io's readFunctionReference into FunctionObjectSpec::reference, for both.

#include "core/Settings.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sph {

struct FunctionDefinition {
    FunctionObjectSpec spec;            // spec.reference: the measured data, if any
};

std::vector<FunctionDefinition> readFunctionDict(const std::filesystem::path& file, int dimension,
                                                 const std::filesystem::path& caseDir);

// "0,1" or "0 1" -> {0, 1}; throws std::invalid_argument (needs at least two columns >= 0).
std::vector<int> parseColumnList(const std::string& text);

} // namespace sph
