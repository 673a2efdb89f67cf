#pragma once
// Which wall patch a force carrier belongs to (forces, functions/Forces.h), and how one
// carrier's force adds to a patch's force and moment. Shared by the three wall treatments:
// DBC and LUST carry the force on wall particles, INTEGRAL on boundary elements.

#include "core/Vec.h"
#include "functions/FunctionContext.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

namespace sph {

struct WallForces {
    std::array<double, 3> pressure{0, 0, 0}, viscous{0, 0, 0};
    std::array<double, 3> pressureMoment{0, 0, 0}, viscousMoment{0, 0, 0};
};

inline std::array<double, 3> cross3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Adds the force fp (pressure) + fv (viscous) acting at x to out, the moment about cofr with
// x - cofr as the lever.
template <int D>
void addWallForce(WallForces& out, const Vec<D>& x, const Vector3& cofr, const Vec<D>& fp, const Vec<D>& fv) {
    std::array<double, 3> arm{0, 0, 0}, p{0, 0, 0}, v{0, 0, 0};
    for (int a = 0; a < D; ++a) {
        arm[a] = x[a] - cofr[a];
        p[a] = fp[a];
        v[a] = fv[a];
        out.pressure[a] += p[a];
        out.viscous[a] += v[a];
    }
    const auto mp = cross3(arm, p), mv = cross3(arm, v);
    for (int a = 0; a < 3; ++a) {
        out.pressureMoment[a] += mp[a];
        out.viscousMoment[a] += mv[a];
    }
}

// A wall particle belongs to the face of its box along whose axis it lies farthest outside
// the inner box; ties (the corners) go to the later axis, so the floor carries the corners
// under it. A tie is equal to round-off (1e-9 of the box size): a diagonal corner particle at
// (W + dp/2, -dp/2) is dp/2 outside along both axes, but W + dp/2 - W need not be dp/2 to the
// last bit, and without the tolerance the two bottom corners went to different faces.
template <int D>
bool inPatch(const FunctionContext::WallPatch& w, std::int64_t id, const Vec<D>& x) {
    if (id < w.first || id >= w.first + w.count) return false;
    if (w.faceAxis < 0) return true;
    double size = 0;
    for (int k = 0; k < D; ++k) size = std::max(size, w.boxMax[k] - w.boxMin[k]);
    const double tie = 1e-9 * size;
    int axis = -1;
    double far = 0;
    bool maxSide = false;
    for (int k = 0; k < D; ++k) {
        const double below = w.boxMin[k] - x[k], above = x[k] - w.boxMax[k];
        const double d = std::max(below, above);
        if (d > tie && d >= far - tie) {
            far = std::max(far, d);
            axis = k;
            maxSide = above > below;
        }
    }
    return axis == w.faceAxis && maxSide == w.faceMax;
}

// A boundary element (INTEGRAL) belongs to a patch by its wall entry's name; a face of a box
// wall (`tank.left`) by its unit normal n (solid -> fluid), which on a box face is +-1 along
// the face's axis: the left face (min side of x) faces +x, the right one -x.
template <int D>
bool elementInPatch(const FunctionContext::WallPatch& w, const std::string& elementPatch, const Vec<D>& n) {
    if (elementPatch != w.name) return false;
    if (w.faceAxis < 0) return true;
    int axis = 0;
    for (int k = 1; k < D; ++k)
        if (std::fabs(n[k]) > std::fabs(n[axis])) axis = k;
    return axis == w.faceAxis && (n[axis] < 0) == w.faceMax;
}

} // namespace sph
