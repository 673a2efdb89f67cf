#pragma once
// Boundary elements of one wall that lie inside another wall (a tank floor under an obstacle
// standing on it, the obstacle's bottom face on the floor) are not wetted surface: the
// INTEGRAL sums must not see them. An element is hidden when its fluid side, the point
// c + eps n just off its centre along its normal, is inside another wall's solid.

#include "boundary/IntegralElements.h"
#include "core/Settings.h"
#include "geometry/CaseSurfaces.h"

#include <cstddef>

namespace sph::geometry {

// Removes the hidden elements of `elements` (patch names = wall entry names); returns how many.
// Box tanks: solid = outside the inner box (open faces unbounded); closed polygons (2-D) and
// closed surfaces (3-D, winding number): their inside. Open polylines hide nothing.
template <int D>
std::size_t removeHiddenElements(BoundaryElementSet<D>& elements, const PreProcessSettings& pre,
                                 const CaseSurfaces& surfaces, double dp);

} // namespace sph::geometry
