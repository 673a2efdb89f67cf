#pragma once
// sphPostProcess -dict FILE: function definitions outside controlDict, a YAML mapping
//   NAME: {type: probes|waterHeight|surgeFront, ...same keys as controlDict functions...,
//          reference: {file: constant/experiments/data.txt, columns: [0, 1]}}
// (a top-level `functions:` mapping, as in controlDict, is accepted as well). Validated like
// controlDict: unknown keys, wrong types and bad values are errors naming file, line and key.
// `reference` (optional) names measured data to overlay on the plots: file relative to the
// case, columns = [time column, value column(s)] counted from 0 (default [0, 1]).

#include "core/Settings.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sph {

struct ReferenceData {
    std::filesystem::path file;         // as given (relative to the case, or absolute)
    std::vector<int> columns{0, 1};
};

struct FunctionDefinition {
    FunctionObjectSpec spec;
    std::optional<ReferenceData> reference;
};

std::vector<FunctionDefinition> readFunctionDict(const std::filesystem::path& file, int dimension,
                                                 const std::filesystem::path& caseDir);

// "0,1" or "0 1" -> {0, 1}; throws std::invalid_argument (needs at least two columns >= 0).
std::vector<int> parseColumnList(const std::string& text);

} // namespace sph
