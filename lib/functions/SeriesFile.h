#pragma once
// Text time series written incrementally: each sample is appended and flushed at once, so a
// run that crashes keeps every sample taken so far. Plus the number formats of the files.

#include "core/Settings.h"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace sph {

// The no-data value: NaN, written as `nan` (numpy, pandas, fluidfoam and foamlib read it).
std::string formatNumber(double v, int precision);        // %.<precision>g, nan, inf, -inf
std::string formatScientific(double v);                   // %.6e as OpenFOAM's log files
std::string formatSampleTime(double t);                   // %.10g; |t| < 1e-15 -> 0
std::string formatPoint(const Vector3& p);                // "(x y z)", %.6g, always 3 components
std::string alignRight(const std::string& s, std::size_t width);
std::string alignLeft(const std::string& s, std::size_t width);   // >= 1 space after s

// Concatenation by appending: GCC 12 warns falsely (-Wrestrict, PR 105651) on
// "literal" + std::string temporaries, which the output code is full of.
template <class... Parts>
std::string cat(const Parts&... parts) {
    std::string s;
    ((s += parts), ...);
    return s;
}

class SeriesFile {
public:
    SeriesFile() = default;
    SeriesFile(const SeriesFile&) = delete;
    SeriesFile& operator=(const SeriesFile&) = delete;
    SeriesFile(SeriesFile&& o) noexcept : f_(o.f_), path_(std::move(o.path_)) { o.f_ = nullptr; }
    ~SeriesFile() { close(); }

    // Creates (truncates) the file. Throws RunError naming it on failure.
    void open(const std::filesystem::path& file);
    // Appends text (one or more whole lines) and flushes. Throws RunError on failure.
    void append(const std::string& text);
    void close();
    bool isOpen() const { return f_ != nullptr; }
    const std::filesystem::path& path() const { return path_; }

private:
    std::FILE* f_ = nullptr;
    std::filesystem::path path_;
};

// The first number of every data line of a series file (lines not starting with '#'),
// in file order; an unreadable or missing file gives an empty list.
std::vector<double> readSampleTimes(const std::filesystem::path& file);

} // namespace sph
