#pragma once
// Checks and geometry shared by the function objects that take locations.

#include "core/Settings.h"
#include "core/Vec.h"
#include "functions/FunctionContext.h"

#include <string>

namespace sph {

// The key path of a function's entry in messages: "functions.<name>.<key>" in controlDict,
// "<name>.<key>" in a -dict file of sphPostProcess.
std::string functionKey(const FunctionContext& ctx, const FunctionObjectSpec& spec, const std::string& key);

// Throws InputError (the dictionary file, the function's line, the key, the location and the
// domain) if a location of `spec` lies outside the domain of the state file. skipAxis: an
// axis not checked (the vertical one for waterHeight, whose vertical coordinate is ignored).
void checkInsideDomain(const FunctionObjectSpec& spec, const FunctionContext& ctx,
                       const std::string& key, const std::string& what, int skipAxis = -1);

// The unit vector against gravity, "up". Throws InputError naming the function if gravity is
// zero (physicalProperties `gravity`).
Vector3 upDirection(const FunctionObjectSpec& spec, const FunctionContext& ctx);

// The axis most nearly along gravity (1 in 2-D, 2 in 3-D for the usual gravity).
int verticalAxis(const Vector3& up);

// The height coordinate s = x . up of a point, and the lowest height of the domain box.
template <int D>
inline double heightOf(const Vec<D>& x, const Vector3& up) {
    double s = 0;
    for (int k = 0; k < D; ++k) s += x[k] * up[k];
    return s;
}
double lowestDomainHeight(const FunctionContext& ctx, const Vector3& up);
double highestDomainHeight(const FunctionContext& ctx, const Vector3& up);

} // namespace sph
