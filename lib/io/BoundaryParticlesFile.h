#pragma once
// <case>/constant/boundaryParticles.h5: the wall particles' normals and distances to the wall
// surface (core/BoundaryParticleData.h), written by sphPreProcess, read by the solver.
//
// Layout (HDF5): datasets "id" (int64, n), "normal" (double, n x D), "distance" (double, n);
// root attributes "dimension" (int) and "nParticles" (int64).

#include "core/BoundaryParticleData.h"

#include <filesystem>

namespace sph {

// Written to a temporary name beside `file` and renamed (a crash never leaves a half file).
// Throws sph::RunError if the arrays differ in length or the file cannot be written.
template <int D>
void writeBoundaryParticles(const std::filesystem::path& file, const BoundaryParticleData<D>& data);

// Throws sph::RunError if the file is missing, unreadable, inconsistent or not D-dimensional.
template <int D>
BoundaryParticleData<D> readBoundaryParticles(const std::filesystem::path& file);

} // namespace sph
