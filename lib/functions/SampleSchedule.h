#pragma once
// When a function object samples (controlDict `sampleInterval`).
//   sampleInterval 0: at every call (every accepted time step, and the start time);
//   sampleInterval T: at the first call at or after each multiple k T of simulated time
//   (measured from t = 0, so a restarted run continues on the same grid).
// A fresh run samples its start time. A restarted run continues from the last sample the
// previous run wrote (postProcessing/<name>/<earlier start>/): no gap and no repeated time.

#include <filesystem>
#include <limits>
#include <optional>

namespace sph {

class SampleSchedule {
public:
    // interval: seconds (0 = every call). last: the last time already sampled by an
    // earlier run (nullopt = none: the first call samples).
    explicit SampleSchedule(double interval = 0, std::optional<double> last = std::nullopt)
        : interval_(interval), last_(last) {}

    bool due(double time) const;
    void taken(double time) { last_ = time; }

    double interval() const { return interval_; }
    std::optional<double> last() const { return last_; }
    // The earliest time of the next sample (-inf: the next call).
    double next() const;

private:
    double interval_;
    std::optional<double> last_;
};

// The last sample time <= startTime (within round-off) written by an earlier run of the
// function `functionDir` (= postProcessing/<name>): the greatest such time over the
// start-time folders before startTime, read from `fileName` in each. nullopt if none.
std::optional<double> previousSampleTime(const std::filesystem::path& functionDir,
                                         const std::string& fileName, double startTime);

// True when two sample times are the same instant (to the 10 digits the files hold).
bool sameSampleTime(double a, double b);

} // namespace sph
