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
// Vertex budget of one primitive or extrusion: beyond it we refuse. Measured end to end (mesh,
// BSP, boundary, STL) a primitive costs ~535 bytes and ~4 us per vertex (sphere($fn=2000), 2e6
// vertices: 1.07 GB, 7.9 s), so 5e6 stays under ~3 GB and ~25 s; the former 1e8 let one
// linear_extrude(slices=99999) of a $fn=1000 circle run for minutes toward 50 GB.
inline constexpr double kMaxPrimitiveVertices = 5e6;
// "too many vertices: N (limit kMaxPrimitiveVertices = 5e+06)".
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
