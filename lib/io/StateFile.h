#pragma once
// <time>/state.h5: every field needed for a bit-exact restart (HDF5, doubles as stored in
// memory, particles in their in-memory order), plus attributes.

#include "core/ParticleSet.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sph {

struct StateInfo {
    double time = 0;
    std::int64_t step = 0;
    double deltaT = 0;                            // last step taken
    int dimension = 0;
    std::map<std::string, double> scalars;        // e.g. c0, Hfluid, dtInitial, excluded
    std::map<std::string, std::string> strings;   // e.g. schemes summary, program version
};

// Extra per-particle arrays an integrator needs to restart exactly (e.g. Verlet's n-1 state).
struct ExtraArray {
    std::string name;
    int components = 1;
    std::vector<double> data;                     // size = n * components
};

// Writes to a temporary name beside `file` and renames, so a crash never leaves a half file.
template <int D>
void writeStateFile(const std::filesystem::path& file, const ParticleSet<D>& particles,
                    const StateInfo& info, const std::vector<ExtraArray>& extras = {});

// Throws sph::RunError if the file is unreadable or its dimension is not D.
template <int D>
void readStateFile(const std::filesystem::path& file, ParticleSet<D>& particles, StateInfo& info,
                   std::vector<ExtraArray>* extras = nullptr);

// The dimension stored in a state file (to pick the template before reading).
int stateFileDimension(const std::filesystem::path& file);

} // namespace sph
