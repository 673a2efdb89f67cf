#pragma once
// The case's kernel (sphSchemes `kernel`) chosen at run time, for sampling: W(r, h) with the
// particle's own h, so variable resolution needs nothing special.

#include "core/Settings.h"
#include "kernels/CubicSpline.h"
#include "kernels/KernelSupport.h"
#include "kernels/QuinticSpline.h"
#include "kernels/WendlandC2.h"

namespace sph {

template <int D>
struct KernelWeight {
    KernelType type = KernelType::wendlandC2;

    double supportOverH() const { return supportRadiusOverH(type); }

    double W(double r, double h) const {
        switch (type) {
        case KernelType::cubicSpline: return CubicSpline<D>(h).W(r);
        case KernelType::quinticSpline: return QuinticSpline<D>(h).W(r);
        case KernelType::wendlandC2: break;
        }
        return WendlandC2<D>(h).W(r);
    }
};

} // namespace sph
