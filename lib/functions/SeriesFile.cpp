#include "functions/SeriesFile.h"

#include "core/InputError.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace sph {

namespace fs = std::filesystem;

std::string formatNumber(double v, int precision) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (v == 0) return "0";   // also -0
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    return buf;
}

std::string formatScientific(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (v == 0) v = 0;        // no -0
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6e", v);
    return buf;
}

std::string formatSampleTime(double t) {
    if (std::fabs(t) < 1e-15) return "0";
    return formatNumber(t, 10);
}

std::string formatPoint(const Vector3& p) {
    std::string s(1, '(');
    for (int k = 0; k < 3; ++k) {
        if (k) s += ' ';
        s += formatNumber(p[k], 6);
    }
    return s += ')';
}

std::string alignRight(const std::string& s, std::size_t width) {
    return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

std::string alignLeft(const std::string& s, std::size_t width) {
    // A column: padded to width, and always followed by at least one space.
    return s.size() >= width ? s + ' ' : s + std::string(width - s.size(), ' ');
}

void SeriesFile::open(const fs::path& file) {
    close();
    path_ = file;
    f_ = std::fopen(file.c_str(), "w");
    if (!f_)
        throw RunError(file.string() + ": cannot create the file (" + std::strerror(errno) + ")");
}

void SeriesFile::append(const std::string& text) {
    if (!f_) throw RunError(path_.string() + ": write to a closed file");
    if (std::fputs(text.c_str(), f_) < 0 || std::fflush(f_) != 0)
        throw RunError(path_.string() + ": cannot write (" + std::strerror(errno) + ")");
}

void SeriesFile::close() {
    if (f_) std::fclose(f_);
    f_ = nullptr;
}

std::vector<double> readSampleTimes(const fs::path& file) {
    std::vector<double> times;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        const auto b = line.find_first_not_of(" \t\r");
        if (b == std::string::npos || line[b] == '#') continue;
        const char* s = line.c_str() + b;
        char* end = nullptr;
        const double t = std::strtod(s, &end);
        if (end != s && std::isfinite(t)) times.push_back(t);
    }
    return times;
}

} // namespace sph
