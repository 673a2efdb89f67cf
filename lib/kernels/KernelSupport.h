#pragma once
// Support radius of each kernel in units of h (W = 0 for r >= supportRadiusOverH * h).

#include "core/Settings.h"

namespace sph {

constexpr double supportRadiusOverH(KernelType k) {
    return k == KernelType::quinticSpline ? 3.0 : 2.0;
}

} // namespace sph
