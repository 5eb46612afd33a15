// geom/resize.cpp — resize() scale factors (GeometryEvaluator::visit(CgaladvNode) RESIZE).
#include "geom/resize.h"

#include <cmath>
#include <string>

namespace bspcsg::geom {

Result<Vec3> ResizeScale(const Vec3& size, const Vec3& newsize, const std::array<bool, 3>& autoSize,
                         int dims) {
  Vec3 scale{1, 1, 1};
  for (int i = 0; i < dims; ++i) {
    if (!std::isfinite(newsize[i])) return Result<Vec3>::Fail("non-finite new size");
    if (newsize[i] > 0) {
      if (!(size[i] > 0))
        return Result<Vec3>::Fail("the object has zero thickness along axis " +
                                  std::to_string(i) + "; set newsize to 0 there");
      scale[i] = newsize[i] / size[i];
    }
  }
  int maxDim = 0;
  for (int i = 1; i < dims; ++i)
    if (newsize[i] > newsize[maxDim]) maxDim = i;
  double autoscale = scale[maxDim];
  Vec3 out = scale;
  for (int i = 0; i < dims; ++i) out[i] = (!autoSize[i] || newsize[i] > 0) ? scale[i] : autoscale;
  return Success(out);
}

}  // namespace bspcsg::geom
