#include "functions/TimeSelection.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace sph {

namespace {

double number(const std::string& s, const std::string& whole) {
    double t = 0;
    if (!parseTimeName(s, t))
        throw std::invalid_argument("-time '" + whole + "': '" + s +
                                    "' is not a time (expected e.g. 0.5, 0.2:1.0, :0.5 or 0.5:)");
    return t;
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

} // namespace

TimeSelection parseTimeSelection(const std::string& text) {
    TimeSelection sel;
    if (trim(text).empty()) throw std::invalid_argument("-time: expected a time or a range, got nothing");
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = text.find(',', start);
        const std::string part = trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (part.empty()) throw std::invalid_argument("-time '" + text + "': empty item in the list");
        TimeSelection::Item it;
        const auto colon = part.find(':');
        if (colon == std::string::npos) {
            it.value = number(part, text);
        } else {
            if (part.find(':', colon + 1) != std::string::npos)
                throw std::invalid_argument("-time '" + text + "': '" + part + "' has more than one ':'");
            it.range = true;
            const std::string a = trim(part.substr(0, colon)), b = trim(part.substr(colon + 1));
            if (!a.empty()) it.lo = number(a, text);
            if (!b.empty()) it.hi = number(b, text);
            if (it.lo && it.hi && *it.lo > *it.hi)
                throw std::invalid_argument("-time '" + text + "': range '" + part + "' is empty (start > end)");
        }
        sel.items.push_back(it);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return sel;
}

std::vector<TimeFolder> selectTimes(const std::vector<TimeFolder>& folders, const TimeSelection& sel) {
    std::vector<TimeFolder> candidates;
    for (const auto& f : folders)
        if (!(sel.noZero && std::fabs(f.time) < 1e-15)) candidates.push_back(f);
    std::set<std::size_t> chosen;
    if (sel.items.empty()) {
        for (std::size_t i = 0; i < candidates.size(); ++i) chosen.insert(i);
    }
    for (const auto& it : sel.items) {
        if (it.range) {
            for (std::size_t i = 0; i < candidates.size(); ++i) {
                const double t = candidates[i].time, tol = 1e-9 * std::max(1.0, std::fabs(t));
                if ((!it.lo || t >= *it.lo - tol) && (!it.hi || t <= *it.hi + tol)) chosen.insert(i);
            }
        } else if (!candidates.empty()) {
            std::size_t best = 0;
            for (std::size_t i = 1; i < candidates.size(); ++i)
                if (std::fabs(candidates[i].time - it.value) < std::fabs(candidates[best].time - it.value)) best = i;
            chosen.insert(best);
        }
    }
    std::vector<TimeFolder> out;
    for (auto i : chosen) out.push_back(candidates[i]);
    std::sort(out.begin(), out.end(), [](const TimeFolder& a, const TimeFolder& b) { return a.time < b.time; });
    if (sel.latestTime) {
        // -latestTime adds the latest time to the selection (alone if -time is not given).
        if (!candidates.empty()) {
            if (sel.items.empty()) out.clear();
            if (out.empty() || out.back().path != candidates.back().path) out.push_back(candidates.back());
        }
    }
    return out;
}

} // namespace sph
