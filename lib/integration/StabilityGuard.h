#pragma once
// The stability guard (docs/stability.md): after every step it looks for non-finite values
// and densities outside the allowed band; before every step it checks that the time step the
// physics allows has not collapsed. A failure names the particle, where it is, the check and
// the step, so a run never limps on with a time step of 1e-9 s.

#include "core/ParticleSet.h"
#include "core/Settings.h"

#include <cstdint>
#include <optional>
#include <string>

namespace sph {

struct GuardFailure {
    std::string check;          // "non-finite value", "density out of band", "time step collapse"
    std::int64_t particleId = -1;
    std::size_t index = 0;
    double position[3] = {0, 0, 0};
    std::string detail;         // the offending value and the allowed range
};

// First failing particle in index order (deterministic), or nothing.
template <int D>
std::optional<GuardFailure> checkParticles(const ParticleSet<D>& p, Real rho0, const StabilityGuardSettings& g);

std::optional<GuardFailure> checkTimeStep(Real dtAllowed, Real dtInitial, const StabilityGuardSettings& g);

std::string describe(const GuardFailure& f, int dimension, std::int64_t step, double time);

} // namespace sph
