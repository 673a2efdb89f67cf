#pragma once
// The OpenFOAM-like header every program prints first.

#include <filesystem>
#include <ostream>
#include <string>

namespace sph {

void printBanner(std::ostream& os, const std::string& program, const std::filesystem::path& caseDir);

// "Sun Dec 13 10:04:04 2026"-style local time, for logs.
std::string currentDateTime();

} // namespace sph
