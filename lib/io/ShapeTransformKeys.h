#pragma once
// The transform keys of a geometry entry (docs/dictionaries.md): `scale: s` (> 0),
// `translate: [x, y(, z)]` and `rotate: {axis: [x, y, z], angle: degrees}` (2-D: about z, axis
// left out or [0, 0, 1]), meaning ShapeSpec's transform x' = R (s x) + translate (core/Settings.h,
// applied by geometry/SurfaceFile.h transformPoint). One reader for every dictionary that
// places a surface: the shapes of system/preProcessDict (walls, fluid, bodies) and the surface
// regions of system/refinementDict, so both accept the same syntax with the same messages.

#include "core/Settings.h"

namespace sph {

class YamlDict;

// Reads scale / translate / rotate of entry e (absent keys: the identity) into s's transform
// fields. Bad values are InputErrors naming e's file, the key's line and the key.
void readShapeTransform(YamlDict& e, int dimension, ShapeSpec& s);

} // namespace sph
