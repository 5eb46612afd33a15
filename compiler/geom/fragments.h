// geom/fragments.h — OpenSCAD 2021.01's fragment count ($fn/$fa/$fs) and exact-degree trig.
#pragma once
#include <string>

#include "geom/result.h"

namespace bspcsg::geom {

// The special variables that control tessellation, as the caller resolved them.
// The caller (evaluator) applies OpenSCAD's "$fa/$fs < 0.01 → 0.01" clamp and its warning.
struct FragmentParams {
  double fn = 0;   // $fn
  double fs = 2;   // $fs
  double fa = 12;  // $fa
};

// Largest fragment count we tessellate. OpenSCAD would try `$fn=1e9` and exhaust memory; a
// sphere of 1e5 fragments already has 5e9 vertices, so even this limit is generous for circles
// and the 3D primitives check their own vertex budget (kMaxPrimitiveVertices).
inline constexpr int kMaxFragments = 100000;
// Vertex budget of one primitive, extrusion or surface(): beyond it we refuse. Measured end to
// end (h5 sweep, this 2-core machine): a lone sphere($fn=1414), 10^6 vertices, needs no BSP
// (3.6 s, 0.66 GB), but as an operand of a boolean it is built into a BSP: sphere($fn=1000)
// minus a cube, 5e5 vertices, 22 s and 1.8 GB; sphere($fn=1414) minus a cube 10^6 vertices,
// 28 s and 3.5 GB. 10^6 keeps any one primitive to about a minute and 4 GB while every real use
// passes: sphere($fn=1000) (5e5), cylinder($fn=10^5) (2e5), surface() of a 700x700 image
// (9.8e5), linear_extrude(slices=1000) of a 999-gon. OpenSCAD has no limit; 5e6 let
// sphere($fn=3000) (4.5e6 vertices) take 23 s and 3.2 GB alone, far more in a boolean.
inline constexpr double kMaxPrimitiveVertices = 1e6;
// "too many vertices: N (limit kMaxPrimitiveVertices = 1e+06)".
std::string TooManyVertices(double n);

// Calc::get_fragments_from_r of 2021.01: 3 if r < 2^-20 or $fn is inf/NaN; trunc(max($fn,3)) if
// $fn > 0; else ceil(max(min(360/$fa, 2πr/$fs), 5)). Fails when the count exceeds kMaxFragments
// or cannot be computed (NaN $fa/$fs).
Result<int> Fragments(double r, double fn, double fs, double fa);
inline Result<int> Fragments(double r, const FragmentParams& p) {
  return Fragments(r, p.fn, p.fs, p.fa);
}

// OpenSCAD's sin_degrees/cos_degrees: exact at multiples of 30° and 45°.
double SinDeg(double deg);
double CosDeg(double deg);

}  // namespace bspcsg::geom
