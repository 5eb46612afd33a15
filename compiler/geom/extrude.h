// geom/extrude.h — linear_extrude and rotate_extrude of a 2D shape, as OpenSCAD 2021.01 builds
// them (GeometryEvaluator extrudePolygon / rotatePolygon): same vertex positions, same side-wall
// triangles. Caps are triangulated by TriangulateShape (OpenSCAD uses libtess2: same vertices,
// possibly other cap triangles, hence another first-appearance vertex order).
#pragma once
#include "bspcsg/mesh.h"
#include "geom/fragments.h"
#include "geom/polygon2d.h"
#include "geom/result.h"

namespace bspcsg::geom {

struct LinearExtrudeParams {
  double height = 100;
  bool center = false;
  double twist = 0;               // degrees; positive turns clockwise seen from +Z
  int slices = 0;                 // > 0: given; 0: computed from twist/scale and $fn/$fa/$fs
  double scaleX = 1, scaleY = 1;  // top scale; negative values count as 0
  FragmentParams fp;
};
// `shape` is what OpenSCAD extrudes: a lone child as is, several children already unioned.
Result<PolyMesh> LinearExtrude(const Polygon2d& shape, const LinearExtrudeParams& p);

// The slice count OpenSCAD 2021.01 computes when `slices` is not given (helix / conical helix /
// diagonal rules of Calc::get_*_slices). Fails beyond kMaxSlices.
Result<int> LinearExtrudeSlices(const Polygon2d& shape, const LinearExtrudeParams& p);
// Most slices we build (same reason as kMaxFragments: hostile $fn must not exhaust memory).
inline constexpr int kMaxSlices = 100000;

struct RotateExtrudeParams {
  double angle = 360;  // degrees; ≤ −360 or > 360 → 360; 0 → empty
  FragmentParams fp;
};
// Fails when the shape has points on both sides of the Y axis.
Result<PolyMesh> RotateExtrude(const Polygon2d& shape, const RotateExtrudeParams& p);

}  // namespace bspcsg::geom
