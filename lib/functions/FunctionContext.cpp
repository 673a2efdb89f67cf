#include "functions/FunctionContext.h"

#include "core/InputError.h"
#include "io/CaseDictionaries.h"
#include "io/StateFile.h"

#include <cmath>
#include <sstream>

namespace sph {

FunctionContext makeFunctionContext(const CaseSettings& s, const StateInfo& start) {
    FunctionContext c;
    c.caseDir = s.caseDir;
    c.dictFile = s.caseDir / "system" / "controlDict";
    c.dimension = s.physics.dimension;
    c.kernel = s.schemes.kernel;
    c.hOverDp = s.schemes.hOverDp;
    c.gravity = s.physics.gravity;
    c.startTime = start.time;

    auto scalar = [&](const char* name, double& out) {
        auto it = start.scalars.find(name);
        if (it == start.scalars.end() || !std::isfinite(it->second)) return false;
        out = it->second;
        return true;
    };
    if (!scalar("rho0", c.rho0)) c.rho0 = s.physics.rho0;
    if (!scalar("gamma", c.gamma)) c.gamma = s.physics.equationOfState.gamma;
    if (!scalar("B", c.B)) {
        const auto& eos = s.physics.equationOfState;
        double c0 = eos.c0;
        if (eos.c0Auto) {
            double H = 0;
            const double g = std::sqrt(c.gravity[0] * c.gravity[0] + c.gravity[1] * c.gravity[1] +
                                       c.gravity[2] * c.gravity[2]);
            c0 = scalar("Hfluid", H) ? eos.coefSound * std::sqrt(g * H) : 0;
        }
        c.B = c0 * c0 * c.rho0 / c.gamma;
    }
    if (!(c.B > 0))
        throw RunError("function objects: cannot find the equation of state's B (state scalar 'B', "
                       "or c0 in constant/physicalProperties): re-run sphPreProcess");
    if (!scalar("dp", c.dp) || !(c.dp > 0)) {
        double h = 0;
        if (scalar("h", h) && h > 0) c.dp = h / c.hOverDp;
        else throw RunError("function objects: the state file holds no particle spacing 'dp': "
                            "re-run sphPreProcess");
    }
    c.viscosity = s.physics.viscosity;
    c.boundary = s.schemes.boundary;
    if (auto it = start.strings.find("wallPatches"); it != start.strings.end()) {
        std::istringstream in(it->second);
        FunctionContext::WallPatch w;
        while (in >> w.name >> w.first >> w.count >> w.boxMin[0] >> w.boxMin[1] >> w.boxMin[2] >> w.boxMax[0] >>
               w.boxMax[1] >> w.boxMax[2])
            c.wallPatches.push_back(w);
    }
    if (auto it = start.strings.find("bodyPatches"); it != start.strings.end()) {
        std::istringstream in(it->second);
        FunctionContext::WallPatch b;
        while (in >> b.name >> b.first >> b.count) c.bodyPatches.push_back(b);
    }
    const char* axis[3] = {"X", "Y", "Z"};
    c.hasDomain = true;
    for (int k = 0; k < c.dimension; ++k) {
        if (!scalar((std::string("domainMin") + axis[k]).c_str(), c.domainMin[k]) ||
            !scalar((std::string("domainMax") + axis[k]).c_str(), c.domainMax[k]))
            c.hasDomain = false;
    }
    return c;
}

} // namespace sph
