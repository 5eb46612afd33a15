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
// Fails when the round joins would make more than kMaxOffsetVertices points (estimated from
// the turn at every vertex, as Clipper spaces them).
Result<Polygon2d> Offset(const Polygon2d& shape, const OffsetParams& p);
// A rounded offset of a 10000-spike star with $fn=1e5 asked Clipper for ~5e8 points (4.2 GB,
// then std::bad_alloc), one of circle(10, $fn=1e5) with $fn=1e5 ~1e7 (over 60 s: Clipper's
// truncated vertices each turn a little). Measured: 250-spike star, $fn=7900, ~9.9e5: 2.1 s, 0.17 GB.
inline constexpr double kMaxOffsetVertices = 1e6;

// Convex hull of all outline vertices of all shapes, exact turns, collinear points dropped;
// one CCW outline from the lexicographically smallest point, not quantised (as OpenSCAD's
// CGAL convex_hull_2 result).
Result<Polygon2d> Hull2d(const std::vector<Polygon2d>& shapes);

// minkowski() of 2D shapes, folded left to right (OpenSCAD's ClipperUtils::applyMinkowski):
// outline-by-outline convolutions, plus each shape translated by a point of every positive
// outline of the other (to fill the insides), unioned with non-zero fill. One shape: as is.
// Beyond 2500 quads, faster where an operand is one convex outline up to Clipper's 2^-16
// truncation (its hull is used): convex ⊕ convex is the merge of the two edge cycles, linear
// time; convex ⊕ other is one convex sweep per edge of the other instead of |convex| quads per
// edge. The same set up to that one unit, but outlines may start at other vertices than
// OpenSCAD's (up to 2500 quads they are OpenSCAD's, vertex for vertex). Fails when the terms of one step would have more than
// kMaxMinkowski2dTerms vertices or kMaxMinkowski2dQuads quads.
Result<Polygon2d> Minkowski2d(const std::vector<Polygon2d>& shapes);
// Budgets of one minkowski() step, measured on the terms Clipper unions (overlapping terms make
// its union superlinear). Sweeps (one convex operand: |convex| + 2 vertices per edge of the
// other): kMaxMinkowski2dTerms vertices in all; a 1000-vertex star ⊕ circle($fn=996) (1e6)
// takes 3.0 s and 156 MB. OpenSCAD's quads (both operands non-convex): kMaxMinkowski2dQuads
// quads; 2500 quads 0.16 s, 4900 0.6 s, 10^4 2.1 s, 19600 16 s. Before, circle($fn=10000) ⊕
// circle($fn=10000) made 10^8 quads and grew past 9 GB.
inline constexpr double kMaxMinkowski2dTerms = 1e6;
inline constexpr double kMaxMinkowski2dQuads = 1e4;

// projection(): cut=false → shadow: every face projected and turned up, unioned twice (the
// second StrictlySimple) as OpenSCAD does; quantised. The first union gets the faces' edges
// with opposite pairs cancelled, chained into loops (the same winding numbers, hence the same
// set; loops may come out in another order or from another start than OpenSCAD's). cut=true → the section of the closed mesh
// with z=0: exact (unquantised, like OpenSCAD's Nef section; rounding-level collinear points
// dropped) when no vertex lies on the plane, else the quantised union of the sections just
// above and just below (so faces lying in the plane are included).
Result<Polygon2d> Projection(const PolyMesh& mesh, bool cut);

}  // namespace bspcsg::geom
