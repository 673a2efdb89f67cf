#pragma once
// The surfaces of a case's walls and bodies (interface 4 of the helpers' agreement, used by
// boundary elements and body mass properties): every wall / body entry of preProcessDict as
// triangles (3-D) or polylines (2-D). Box walls (tanks) are their inner faces minus the open
// faces, primitives are tessellated with pieces of about dp, surface files come after their
// transforms (2-D: the slice, then the transform).
// Orientation: normals point out of the SOLID (into the fluid) for walls - for a tank that is
// into the tank - and out of the body for bodies (Polyline2D: normal of a -> b = (dy, -dx)/|b - a|,
// so tank loops run clockwise).

#include "core/Settings.h"
#include "geometry/TriangleSurface.h"

#include <filesystem>
#include <string>
#include <vector>

namespace sph::geometry {

struct CaseSurfaces {
    std::vector<TriangleSurface> walls3, bodies3;   // 3-D, in dictionary order
    std::vector<Polyline2D> walls2, bodies2;        // 2-D; an entry may give several (slices, open tanks)
    std::vector<std::string> notes;                 // e.g. orientation repaired
};

// Throws sph::InputError for missing or bad surface files (naming preProcessDict's entry and
// the file). Names of the pieces are the entries' names.
CaseSurfaces buildCaseSurfaces(const PreProcessSettings& pre, int dimension,
                               const std::filesystem::path& caseDir);

} // namespace sph::geometry
