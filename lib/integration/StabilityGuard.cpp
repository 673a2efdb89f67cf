#include "integration/StabilityGuard.h"

#include <cmath>
#include <sstream>

namespace sph {

template <int D>
std::optional<GuardFailure> checkParticles(const ParticleSet<D>& p, Real rho0, const StabilityGuardSettings& g) {
    const std::size_t n = p.size();
    const Real lo = g.rhoMinRatio * rho0, hi = g.rhoMaxRatio * rho0;
    // Parallel scan for the lowest failing index keeps the verdict independent of threads.
    std::size_t first = n;
#pragma omp parallel for schedule(static) reduction(min : first) if (n >= 2000)  // one loop: kParallelMin, FluidSolver.cpp
    for (std::size_t i = 0; i < n; ++i) {
        const bool finite = isFinite(p.x[i]) && isFinite(p.v[i]) && std::isfinite(p.rho[i]);
        if (!finite || p.rho[i] < lo || p.rho[i] > hi) first = std::min(first, i);
    }
    if (first == n) return std::nullopt;

    GuardFailure f;
    f.index = first;
    f.particleId = p.id[first];
    for (int k = 0; k < D; ++k) f.position[k] = p.x[first][k];
    std::ostringstream s;
    const bool finite = isFinite(p.x[first]) && isFinite(p.v[first]) && std::isfinite(p.rho[first]);
    if (!finite) {
        f.check = "non-finite value";
        s << "rho = " << p.rho[first] << ", |U| = " << norm(p.v[first]);
    } else {
        f.check = "density out of band";
        s << "rho = " << p.rho[first] << " kg/m^3, allowed [" << lo << ", " << hi << "]";
    }
    s << " (" << (p.type[first] == 0 ? "fluid" : p.type[first] == 1 ? "wall" : "body") << " particle)";
    f.detail = s.str();
    return f;
}

std::optional<GuardFailure> checkTimeStep(Real dtAllowed, Real dtInitial, const StabilityGuardSettings& g) {
    if (std::isfinite(dtAllowed) && dtAllowed >= g.minDeltaTRatio * dtInitial) return std::nullopt;
    GuardFailure f;
    f.check = "time step collapse";
    std::ostringstream s;
    s << "allowed deltaT = " << dtAllowed << " s is below " << g.minDeltaTRatio << " x the first step's "
      << dtInitial << " s";
    f.detail = s.str();
    return f;
}

std::string describe(const GuardFailure& f, int dimension, std::int64_t step, double time) {
    std::ostringstream s;
    s << "stability guard: " << f.check << " at step " << step << " (Time = " << time << ")";
    if (f.particleId >= 0) {
        s << ": particle " << f.particleId << " at (" << f.position[0] << " " << f.position[1];
        if (dimension == 3) s << " " << f.position[2];
        s << ")";
    }
    s << ": " << f.detail;
    return s.str();
}

template std::optional<GuardFailure> checkParticles<2>(const ParticleSet<2>&, Real, const StabilityGuardSettings&);
template std::optional<GuardFailure> checkParticles<3>(const ParticleSet<3>&, Real, const StabilityGuardSettings&);

} // namespace sph
