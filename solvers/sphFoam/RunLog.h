#pragma once
// OpenFOAM-like progress lines and the closing timing breakdown.

#include <chrono>
#include <cstdint>
#include <ctime>
#include <ostream>
#include <string>

namespace sph {

class RunClock {
public:
    RunClock() : wall0_(std::chrono::steady_clock::now()), cpu0_(std::clock()) {}
    double clockTime() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
    }
    double executionTime() const { return double(std::clock() - cpu0_) / CLOCKS_PER_SEC; }

private:
    std::chrono::steady_clock::time_point wall0_;
    std::clock_t cpu0_;
};

struct TimingBreakdown {
    double neighbours = 0, interactions = 0, integration = 0, adaptivity = 0, io = 0, total = 0;
};

void printTimingBreakdown(std::ostream& os, const TimingBreakdown& t, std::int64_t steps, std::size_t particles);

// "about 1 min 20 s" for an estimated remaining time.
std::string formatDuration(double seconds);

} // namespace sph
