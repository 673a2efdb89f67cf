#include "functions/SampleSchedule.h"

#include "functions/SeriesFile.h"
#include "io/TimeFolders.h"

#include <algorithm>
#include <cmath>
#include <system_error>

namespace sph {

namespace fs = std::filesystem;

bool sameSampleTime(double a, double b) {
    return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

double SampleSchedule::next() const {
    if (!last_) return -std::numeric_limits<double>::infinity();
    if (interval_ <= 0) return *last_;
    // The grid point after the last sample's grid interval.
    const double k = std::floor(*last_ / interval_ + 1e-6);
    return (k + 1) * interval_;
}

bool SampleSchedule::due(double time) const {
    if (!last_) return true;
    if (interval_ <= 0) return time > *last_ && !sameSampleTime(time, *last_);
    return time >= next() - 1e-6 * interval_ && !sameSampleTime(time, *last_);
}

std::optional<double> previousSampleTime(const fs::path& functionDir, const std::string& fileName,
                                         double startTime) {
    std::optional<double> best;
    std::error_code ec;
    if (!fs::is_directory(functionDir, ec)) return best;
    for (const auto& e : fs::directory_iterator(functionDir, ec)) {
        double t0 = 0;
        if (!e.is_directory(ec) || !parseTimeName(e.path().filename().string(), t0)) continue;
        if (t0 >= startTime || sameSampleTime(t0, startTime)) continue;   // not an earlier run
        for (double t : readSampleTimes(e.path() / fileName))
            if ((t <= startTime || sameSampleTime(t, startTime)) && (!best || t > *best)) best = t;
    }
    return best;
}

} // namespace sph
