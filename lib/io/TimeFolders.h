#pragma once
// OpenFOAM-style time folders: names, listing, the <case>.pvd collection, purgeWrite.

#include <filesystem>
#include <string>
#include <vector>

namespace sph {

// OpenFOAM's "general" time format with precision 6: 0, 0.05, 0.1, 1, 1.25, 1e-05.
std::string timeName(double t);
// The same with `precision` significant digits (OpenFOAM's timePrecision).
std::string timeName(double t, int precision);

// True if `name` is a time-folder name: the whole name parses as a finite number
// ("0", "0.05", "1e-05", "-0.1"); false for "0.orig", "system", "inf", " 1".
bool parseTimeName(const std::string& name, double& t);

struct TimeFolder {
    double time;
    std::filesystem::path path;
};

// Every sub-folder of caseDir whose name parses as a number, sorted by time.
std::vector<TimeFolder> listTimeFolders(const std::filesystem::path& caseDir);

// Rewrites <case>/<caseName>.pvd listing every time folder holding particles.vtp
// (temporary name, then rename).
void writePvd(const std::filesystem::path& caseDir);

// <caseDir>/<name of caseDir>.pvd (the case's name taken from its absolute, normalised path).
std::filesystem::path pvdFile(const std::filesystem::path& caseDir);

// Keep only the newest `keep` time folders other than 0 (keep <= 0: keep all).
void purgeTimeFolders(const std::filesystem::path& caseDir, int keep);

// Writes `text` to a temporary file beside `file` and renames it over `file` (creating
// missing parent folders). Throws sph::RunError on failure.
void writeTextAtomic(const std::filesystem::path& file, const std::string& text);

// Flushes the finished temporary file `tmp` to disk and renames it over `file` (both in the
// same folder). On failure removes `tmp` and throws sph::RunError naming `file`.
void commitTempFile(const std::filesystem::path& tmp, const std::filesystem::path& file);

} // namespace sph
