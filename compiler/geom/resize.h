// geom/resize.h — resize(): OpenSCAD 2021.01's scale factors from a bounding box.
#pragma once
#include <array>

#include "bspcsg/mesh.h"
#include "geom/result.h"

namespace bspcsg::geom {

// size: the child's bounding-box extent; newsize ≤ 0 keeps that axis (scale 1) unless `autoSize`
// is set for it, in which case it takes the scale of the axis with the largest newsize (first on
// ties). dims = 2 looks at x, y only (z scale 1). A zero extent with newsize > 0 is an error.
Result<Vec3> ResizeScale(const Vec3& size, const Vec3& newsize, const std::array<bool, 3>& autoSize,
                         int dims = 3);

}  // namespace bspcsg::geom
