#include "RunLog.h"

#include <cstdio>
#include <iomanip>

namespace sph {

std::string formatDuration(double s) {
    char buf[64];
    if (s < 60)
        std::snprintf(buf, sizeof buf, "%.0f s", s);
    else if (s < 3600)
        std::snprintf(buf, sizeof buf, "%d min %02d s", int(s / 60), int(s) % 60);
    else
        std::snprintf(buf, sizeof buf, "%d h %02d min", int(s / 3600), (int(s) % 3600) / 60);
    return buf;
}

void printTimingBreakdown(std::ostream& os, const TimingBreakdown& t, std::int64_t steps, std::size_t particles) {
    const double total = t.total > 0 ? t.total : 1;
    auto line = [&](const char* name, double v) {
        os << "    " << std::left << std::setw(26) << name << std::right << std::setw(10) << std::fixed
           << std::setprecision(3) << v << " s " << std::setw(6) << std::setprecision(1) << 100 * v / total << " %\n";
    };
    os << "\nTiming breakdown (wall clock)\n";
    line("neighbour search", t.neighbours);
    line("interactions", t.interactions);
    line("integration", t.integration);
    line("adaptivity (split/merge)", t.adaptivity);
    line("I/O", t.io);
    const double other = t.total - t.neighbours - t.interactions - t.integration - t.adaptivity - t.io;
    line("other", other > 0 ? other : 0);
    line("total", t.total);
    if (t.total > 0 && steps > 0)
        os << "    " << std::setprecision(3) << std::defaultfloat << double(steps) * double(particles) / t.total / 1e6
           << " M particle-steps/s (" << steps << " steps, " << particles << " particles)\n";
    os << std::defaultfloat;
}

} // namespace sph
