#include "io/ShapeTransformKeys.h"

#include "io/YamlDict.h"

namespace sph {

void readShapeTransform(YamlDict& e, int dimension, ShapeSpec& s) {
    s.scale = e.getNumber("scale", 1, Range::positive());
    s.translate = e.getVector("translate", dimension, {0, 0, 0});
    if (e.has("rotate")) {
        YamlDict r = e.subDict("rotate");
        if (dimension == 3) {
            s.rotateAxis = r.requireVector("axis", 3);
            if (s.rotateAxis == Vector3{0, 0, 0}) r.fail("axis", "expected a non-zero axis vector");
        } else {
            s.rotateAxis = r.getVector("axis", 3, {0, 0, 1});
            if (s.rotateAxis[0] != 0 || s.rotateAxis[1] != 0 || s.rotateAxis[2] == 0)
                r.fail("axis", "2-D rotations turn about z: leave 'axis' out (or give [0, 0, 1])");
            s.rotateAxis = {0, 0, s.rotateAxis[2] > 0 ? 1.0 : -1.0};
        }
        s.rotateAngle = r.requireNumber("angle");
        r.finish();
    }
}

} // namespace sph
