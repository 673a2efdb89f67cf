#include "functions/Locations.h"

#include "core/InputError.h"
#include "functions/SeriesFile.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

std::string functionKey(const FunctionContext& ctx, const FunctionObjectSpec& spec, const std::string& key) {
    std::string k = ctx.dictFile.filename() == "controlDict" ? "functions." : "";
    k += spec.name;
    k += '.';
    k += key;
    return k;
}

void checkInsideDomain(const FunctionObjectSpec& spec, const FunctionContext& ctx,
                       const std::string& key, const std::string& what, int skipAxis) {
    if (!ctx.hasDomain) return;
    auto vec = [&](const Vector3& v) {
        std::string s = "(";
        for (int k = 0; k < ctx.dimension; ++k) {
            if (k) s += ' ';
            s += formatNumber(v[k], 6);
        }
        return s + ")";
    };
    for (std::size_t i = 0; i < spec.locations.size(); ++i) {
        const Vector3& x = spec.locations[i];
        for (int k = 0; k < ctx.dimension; ++k) {
            if (k == skipAxis) continue;
            if (x[k] >= ctx.domainMin[k] && x[k] <= ctx.domainMax[k]) continue;
            throw InputError(ctx.dictFile.string(), spec.line, functionKey(ctx, spec, key),
                             what + " " + std::to_string(i) + " of function '" + spec.name + "' at " +
                                 vec(x) + " lies outside the domain " + vec(ctx.domainMin) + " .. " +
                                 vec(ctx.domainMax));
        }
    }
}

Vector3 upDirection(const FunctionObjectSpec& spec, const FunctionContext& ctx) {
    const Vector3& g = ctx.gravity;
    const double n = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (!(n > 0))
        throw InputError((ctx.caseDir / "constant" / "physicalProperties").string(), 0, "gravity",
                         "function '" + spec.name + "' (" + spec.type +
                             ") measures along the vertical and needs a non-zero gravity");
    return {-g[0] / n, -g[1] / n, -g[2] / n};
}

int verticalAxis(const Vector3& up) {
    int a = 0;
    for (int k = 1; k < 3; ++k)
        if (std::fabs(up[k]) > std::fabs(up[a])) a = k;
    return a;
}

namespace {
double extremeHeight(const FunctionContext& ctx, const Vector3& up, bool lowest) {
    double best = lowest ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    const int corners = 1 << ctx.dimension;
    for (int c = 0; c < corners; ++c) {
        double s = 0;
        for (int k = 0; k < ctx.dimension; ++k)
            s += ((c >> k) & 1 ? ctx.domainMax[k] : ctx.domainMin[k]) * up[k];
        best = lowest ? std::min(best, s) : std::max(best, s);
    }
    return best;
}
} // namespace

double lowestDomainHeight(const FunctionContext& ctx, const Vector3& up) { return extremeHeight(ctx, up, true); }
double highestDomainHeight(const FunctionContext& ctx, const Vector3& up) { return extremeHeight(ctx, up, false); }

} // namespace sph
