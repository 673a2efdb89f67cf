#pragma once
// The initial state of a case, from the typed preProcessDict, physicalProperties and
// sphSchemes (no files involved): wall and fluid particles on the case lattice, at rest, with
// a hydrostatic density. sphPreProcess writes the result; tests call it directly.
//
// Rules (docs/preprocessing.md):
// - lattice spacing dp, points at origin + (i + 1/2) dp, origin = first wall's min corner;
// - walls nLayers = ceil(supportRadiusOverH(kernel) * hOverDp) particles thick;
// - walls win over fluid; a later fluid entry never fills a point filled before;
// - surface walls (files, primitives): lattice points inside the solid within nLayers dp of
//   its surface; fluid stays at least dp/2 from every wall and body surface;
// - bodies: every lattice point inside the body not taken by a wall (type 2);
// - particles ordered walls first, then fluid, then bodies (entries in dictionary order),
//   ids 0..n-1;
// - mass = rho dp^D (initial density x lattice volume), bodies: body density x dp^D,
//   h = hOverDp dp, v = 0, level 0;
// - rho = rho0 (1 + rho0 g depth / B)^(1/gamma), B = c0^2 rho0 / gamma, so that the Tait
//   pressure B((rho/rho0)^gamma - 1) equals rho0 g depth;
// - c0: auto = coefSound sqrt(g Hfluid).

#include "core/BoundaryParticleData.h"
#include "core/InputError.h"
#include "core/ParticleSet.h"
#include "core/Settings.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sph::geometry {

// File names used in error messages (the program passes the case's real paths).
struct BuildOptions {
    std::string preProcessFile = "system/preProcessDict";
    std::string physicalPropertiesFile = "constant/physicalProperties";
    std::filesystem::path caseDir = ".";   // surface files are relative to it
};

struct EntryCount {
    std::string name;
    bool wall = false;          // wall or fluid entry
    bool body = false;          // a bodies entry (wall is false)
    std::string kind;           // box | fillBelow | stl | sphere | ...
    std::size_t count = 0;      // particles this entry produced
    std::size_t alreadyFilled = 0;  // fluid: lattice points an earlier entry had filled
    std::size_t clipped = 0;        // fluid: points of its region in a wall or outside the tank
};

template <int D>
struct InitialParticles {
    ParticleSet<D> particles;          // walls first, then fluid, then bodies
    std::vector<Real> p;               // Tait pressure of each particle
    std::vector<EntryCount> entries;   // walls in order, then fluids, then bodies in order
    std::vector<std::string> warnings;
    std::vector<std::string> notes;    // repairs made to the input (orientation), for the log
    // Every wall particle (ids 0..nWall-1, in order): the normal and distance of the nearest
    // wall surface (constant/boundaryParticles.h5, docs/preprocessing.md "Wall normals").
    BoundaryParticleData<D> boundary;
    // Per wall entry (in order): for a `box` tank, its inner faces as the particles represent
    // them (an off-lattice face moved to its lattice plane, see BoxWall::snapToLattice); for
    // other walls the entry is unused (zero). Boundary elements and forces use these faces.
    std::vector<Box> wallBoxes;

    std::size_t nWall = 0;
    std::size_t nFluid = 0;
    std::size_t nBody = 0;
    Real dp = 0;
    Real h = 0;
    Real supportRadius = 0;            // supportRadiusOverH * h
    int nLayers = 0;
    Vec<D> latticeOrigin;
    Box domain;                        // given, or wall particles' bounds grown by the support
    bool domainGiven = false;
    Real gravity = 0;                  // |g|
    int verticalAxis = D - 1;          // lattice axis most aligned with -g (columns)
    Real Hfluid = 0;                   // vertical extent of the fluid
    Real c0 = 0;
    bool c0Auto = true;
    Real B = 0;
    Real rho0 = 0;
    Real gamma = 0;

    std::size_t bytesPerParticle() const {
        return 2 * sizeof(Vec<D>) + 3 * sizeof(Real) + sizeof(std::uint8_t) +
               sizeof(std::int64_t) + sizeof(std::int8_t);
    }
};

// Wall thickness in particles: ceil(supportRadiusOverH * hOverDp) (at least one support).
int wallLayers(const Schemes& schemes);

// rho0 (1 + rho0 g depth / B)^(1/gamma): the density whose Tait pressure is rho0 g depth.
Real hydrostaticDensity(Real rho0, Real B, Real gamma, Real g, Real depth);

// Tait equation of state p = B ((rho/rho0)^gamma - 1).
Real taitPressure(Real rho, Real rho0, Real B, Real gamma);

// Builds the initial particles. Throws sph::InputError for geometry the settings describe
// but that cannot be built (empty boxes, no fluid particle, a particle outside the domain,
// c0: auto without gravity, unsupported wall kinds, a lattice too fine to index).
template <int D>
InitialParticles<D> buildInitialParticles(const PreProcessSettings& pre,
                                          const PhysicalProperties& physics,
                                          const Schemes& schemes,
                                          const BuildOptions& options = {});

extern template InitialParticles<2> buildInitialParticles<2>(const PreProcessSettings&,
                                                             const PhysicalProperties&,
                                                             const Schemes&, const BuildOptions&);
extern template InitialParticles<3> buildInitialParticles<3>(const PreProcessSettings&,
                                                             const PhysicalProperties&,
                                                             const Schemes&, const BuildOptions&);

} // namespace sph::geometry
