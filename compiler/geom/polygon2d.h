// geom/polygon2d.h — the 2D shape type: a set of closed contours (OpenSCAD's Polygon2d).
#pragma once
#include <array>
#include <vector>

#include "geom/result.h"

namespace bspcsg::geom {

using Vec2 = std::array<double, 2>;

struct Outline2d {
  std::vector<Vec2> vertices;  // closed implicitly (last → first)
  bool positive = true;        // after sanitising: true = outer (CCW), false = hole (CW)
};

// A 2D shape. `sanitized` = the outlines went through Clipper (quantised to 1/65536, non
// self-intersecting, outer contours CCW and holes CW, in Clipper's PolyTree order). Exact shapes
// (circle, square) are not sanitised: their single outline is CCW; their vertices are exact.
struct Polygon2d {
  std::vector<Outline2d> outlines;
  bool sanitized = false;
  bool Empty() const { return outlines.empty(); }
};

// OpenSCAD 2021.01 scales 2D coordinates by 2^16 and truncates toward zero (ClipperUtils).
inline constexpr double kClipperScale = 65536.0;
// Largest |coordinate| Clipper 1 accepts when scaled (its hiRange is 2^62; we stay well inside so
// products in its 128-bit tests cannot overflow): beyond it a 2D operation fails.
inline constexpr double kMaxClipperCoord = 4.0e12;

// Signed area (positive for CCW outlines), summed over outlines.
double SignedArea(const Polygon2d& poly);
double SignedArea(const Outline2d& outline);

// 2x3 affine transform [a b tx; c d ty] applied to every vertex. OpenSCAD: a zero determinant
// empties the shape, a negative one re-sanitises it (orientation restored through Clipper).
struct Affine2 {
  double a = 1, b = 0, tx = 0, c = 0, d = 1, ty = 0;
};
Result<Polygon2d> Transform(const Polygon2d& poly, const Affine2& m);

}  // namespace bspcsg::geom
