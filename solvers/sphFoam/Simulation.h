#pragma once
// sphFoam's run: load the start time folder, then the main loop
//   neighbours + interactions (prepareStep), integrate (advance), guard, write.

#include "io/CaseDictionaries.h"

namespace sph {

// Returns the process exit status: 0 success, 2 the stability guard stopped the run.
int runSimulation(const CaseSettings& settings);

} // namespace sph
