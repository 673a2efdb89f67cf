#pragma once
// <case>/constant/boundaryElements (HDF5, no extension, DESIGN.md section 3) and its ParaView
// twin <case>/constant/boundaryElements.vtp: the wall surfaces cut into elements for the
// INTEGRAL wall condition (boundary/IntegralElements.h).
//
// HDF5 layout (docs/output-formats.md, docs/preprocessing.md "Boundary elements and bodies"):
//   "centre"   double n x D       element centre (centroid)
//   "normal"   double n x D       unit normal from the solid INTO THE FLUID
//   "area"     double n           area (length in 2-D)
//   "patch"    int32  n           index into the attribute "patches"
//   "vertices" double n x (D*D)   the D corners, a -> b (2-D) or a, b, c (3-D), oriented so
//                                 that the normal is (dy, -dx)/|b - a| or (b-a)x(c-a)/|...|
//   attributes "dimension" (int), "nElements" (int64), "formatVersion" (int),
//              "patches" (array of strings: the wall entry names)
// VTP: PolyData, binary appended (raw, as io/VtpWriter.cpp), single precision; 2-D elements
// as line cells (z = 0), 3-D as triangle cells; cell arrays "normal" (3 components), "area"
// and "patch".

#include "boundary/IntegralElements.h"

#include <filesystem>

namespace sph {

// Both written to a temporary name beside `file` and renamed. Throws sph::RunError if the
// arrays differ in length or the file cannot be written.
template <int D>
void writeBoundaryElements(const std::filesystem::path& file, const BoundaryElementSet<D>& e);

template <int D>
void writeBoundaryElementsVtp(const std::filesystem::path& file, const BoundaryElementSet<D>& e);

// Throws sph::RunError if the file is missing, unreadable, inconsistent or not D-dimensional.
template <int D>
BoundaryElementSet<D> readBoundaryElements(const std::filesystem::path& file);

} // namespace sph
