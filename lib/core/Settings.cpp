#include "core/Settings.h"

namespace sph {

std::string toString(KernelType k) {
    switch (k) {
        case KernelType::wendlandC2: return "wendlandC2";
        case KernelType::cubicSpline: return "cubicSpline";
        case KernelType::quinticSpline: return "quinticSpline";
    }
    return "?";
}
std::string toString(BoundaryType b) {
    switch (b) {
        case BoundaryType::dbc: return "dbc";
        case BoundaryType::lust: return "lust";
        case BoundaryType::integral: return "integral";
    }
    return "?";
}
std::string toString(DensityDiffusionType d) {
    switch (d) {
        case DensityDiffusionType::none: return "none";
        case DensityDiffusionType::molteni: return "molteni";
        case DensityDiffusionType::fourtakas: return "fourtakas";
    }
    return "?";
}
std::string toString(TimeScheme t) {
    return t == TimeScheme::symplectic ? "symplectic" : "verlet";
}
std::string toString(ViscosityType v) {
    return v == ViscosityType::artificial ? "artificial" : "laminar";
}
std::string toString(WriteControl w) {
    switch (w) {
        case WriteControl::adjustableRunTime: return "adjustableRunTime";
        case WriteControl::runTime: return "runTime";
        case WriteControl::timeStep: return "timeStep";
    }
    return "?";
}
std::string toString(StartFrom s) {
    return s == StartFrom::startTime ? "startTime" : "latestTime";
}

} // namespace sph
