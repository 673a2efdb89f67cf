#pragma once
// OpenFOAM's -time option: a comma-separated list of times and ranges
//   0.5        the stored time nearest to 0.5
//   0.2:1.0    every stored time in [0.2, 1.0]
//   :0.5       every stored time up to 0.5
//   0.5:       every stored time from 0.5
// plus -latestTime and -noZero.

#include "io/TimeFolders.h"

#include <optional>
#include <string>
#include <vector>

namespace sph {

struct TimeSelection {
    struct Item {
        bool range = false;
        std::optional<double> lo, hi;   // range bounds (absent = open)
        double value = 0;               // single value
    };
    std::vector<Item> items;            // empty = every time
    bool latestTime = false;
    bool noZero = false;
};

// Parses the argument of -time; throws std::invalid_argument with a one-line message.
TimeSelection parseTimeSelection(const std::string& text);

// The selected folders, in time order, without repeats.
std::vector<TimeFolder> selectTimes(const std::vector<TimeFolder>& folders, const TimeSelection& sel);

} // namespace sph
