// geom/ops2d.h — 2D operations as OpenSCAD 2021.01 performs them through Clipper 1:
// booleans, offset, hull and projection of a 3D mesh. Every result is sanitised (quantised to
// 1/65536, outer CCW, holes CW).
#pragma once
#include <vector>

#include "bspcsg/mesh.h"
#include "geom/fragments.h"
#include "geom/polygon2d.h"
#include "geom/result.h"

namespace bspcsg::geom {

enum class Op2d { kUnion, kDifference, kIntersection };

// Union of all; the first minus all others; intersection as a chain of binary steps
// (OpenSCAD's ClipperUtils::apply). Non-zero fill. Empty input → empty.
Result<Polygon2d> Boolean2d(Op2d op, const std::vector<Polygon2d>& shapes);

// offset(r=) when `round`, else offset(delta=, chamfer). Round joins use Fragments(|r|) and
// OpenSCAD's arc tolerance |r|·(1 − cos_d(180/n)); miter joins have limit 10^6 (OpenSCAD).
struct OffsetParams {
  double amount = 1;  // r or delta; negative insets
  bool round = true;
  bool chamfer = false;  // only for delta
  FragmentParams fp;
};
Result<Polygon2d> Offset(const Polygon2d& shape, const OffsetParams& p);

// Convex hull of all outline vertices of all shapes, exact turns, collinear points dropped;
// one CCW outline from the lexicographically smallest point, not quantised (as OpenSCAD's
// CGAL convex_hull_2 result).
Result<Polygon2d> Hull2d(const std::vector<Polygon2d>& shapes);

// minkowski() of 2D shapes, folded left to right (OpenSCAD's ClipperUtils::applyMinkowski):
// outline-by-outline convolutions, plus each shape translated by a point of every positive
// outline of the other (to fill the insides), unioned with non-zero fill. One shape: as is.
Result<Polygon2d> Minkowski2d(const std::vector<Polygon2d>& shapes);

// projection(): cut=false → shadow: every face projected and turned up, unioned twice (the
// second StrictlySimple) as OpenSCAD does; quantised. cut=true → the section of the closed mesh
// with z=0: exact (unquantised, like OpenSCAD's Nef section; rounding-level collinear points
// dropped) when no vertex lies on the plane, else the quantised union of the sections just
// above and just below (so faces lying in the plane are included).
Result<Polygon2d> Projection(const PolyMesh& mesh, bool cut);

}  // namespace bspcsg::geom
