// tests/front/models_test.cpp — realistic OpenSCAD 2021.01 models (written for these tests) parse
// without a single diagnostic, with exact statement counts and selected trees.
#include <gtest/gtest.h>

#include "front/ast_dump.h"
#include "test_util.h"

namespace bspcsg::front::testing {
namespace {

const char* const kBoxWithLid = R"(// Parametric box with a lid.
/* [Dimensions] */
width = 60;      // [20:100]
depth = 40;
height = 25;
wall = 2.4;
corner_r = 3;
lid_gap = 0.3;
$fa = 6; $fs = 0.5;

module rounded_square(size, r) {
  offset(r = r) offset(delta = -r) square(size, center = true);
}

module shell(size, r, t) {
  difference() {
    linear_extrude(height = size.z) rounded_square([size.x, size.y], r);
    translate([0, 0, t])
      linear_extrude(height = size.z) rounded_square([size.x - 2 * t, size.y - 2 * t], max(r - t, 0.01));
  }
}

module place_corners(size, inset = 0) {
  for (sx = [-1, 1], sy = [-1, 1])
    translate([sx * (size.x / 2 - inset), sy * (size.y / 2 - inset), 0]) children();
}

module lid(size, r, t, gap) {
  union() {
    linear_extrude(height = t) rounded_square([size.x, size.y], r);
    translate([0, 0, t])
      linear_extrude(height = t) rounded_square([size.x - 2 * t - 2 * gap, size.y - 2 * t - 2 * gap], r);
  }
}

shell([width, depth, height], corner_r, wall);
place_corners([width, depth], inset = 6) cylinder(d = 3, h = height - 1, $fn = 16);
translate([width + 10, 0, 0]) lid([width, depth], corner_r, wall, lid_gap);
%translate([0, 0, height + 1]) lid([width, depth], corner_r, wall, lid_gap);
)";

const char* const kFunctionLibrary = R"(// Functional helpers in the style of common libraries.
function sum(v, i = 0) = i >= len(v) ? 0 : v[i] + sum(v, i + 1);
function cumsum(v) = [for (i = [0:len(v) - 1]) sum([for (j = [0:i]) v[j]])];
function reverse(v) = [for (i = [len(v) - 1:-1:0]) v[i]];
function flatten(l) = [for (a = l) each a];
function range(n) = [for (i = 0; i < n; i = i + 1) i];
function fib(n) = [for (i = 0, a = 0, b = 1; i < n; i = i + 1, t = b, b = a + b, a = t) a];
function circle_pts(r, n = 12) = [for (i = [0:n - 1]) let (a = 360 * i / n) [r * cos(a), r * sin(a)]];
function map(f, v) = [for (x = v) f(x)];
function compose(f, g) = function(x) f(g(x));
function clamp(x, lo = 0, hi = 1) = min(max(x, lo), hi);
function is_vec3(v) = is_list(v) && len(v) == 3 && is_num(v.x) && is_num(v.y) && is_num(v.z);
function unit(v) = let (n = norm(v)) assert(n > 0, "zero vector") v / n;
function lerp(a, b, t) = a + (b - a) * t;
function poly_area(p) = abs(sum([for (i = [0:len(p) - 1]) cross(p[i], p[(i + 1) % len(p)])])) / 2;
function select(v, idx) = [for (i = idx) if (i >= 0 && i < len(v)) v[i] else undef];
function smooth(t) = t * t * (3 - 2 * t);
function deg(x) = x * 180 / PI;
function safe_div(a, b) = b == 0 ? (a == 0 ? 0 : sign(a) * 1e300) : a / b;
function pow2(x) = 2 ^ x;
function neg_sq(x) = -x ^ 2;
square_it = function (x) x * x;
twice = compose(square_it, function (y) y + 1);
echo(sum([1, 2, 3]), cumsum([1, 2, 3]), reverse([1, 2, 3]), flatten([[1], [2, 3]]));
echo(fib(10), map(square_it, range(5)), twice(2), clamp(3), unit([3, 4, 0]));
echo(str("area=", poly_area(circle_pts(10, 64))), search("a", "banana", 0), chr([72, 105]));
echo(lookup(1.5, [[0, 0], [1, 10], [2, 20]]), version(), version_num(), is_vec3([1, 2, 3]));
assert(len(range(3)) == 3);
)";

const char* const kStatements = R"(// Statement forms, modifiers and children.
use <missing_but_irrelevant.scad>
module frame(n = 4) {
  echo(str("children: ", $children));
  for (i = [0:$children - 1]) translate([i * 12, 0, 0]) children(i);
  if ($children == 0) cube(1);
  else if ($children > n) echo("too many");
  else { }
}
frame() {
  cube(5);
  sphere(3);
  #cylinder(h = 5, r = 2);
  !rotate([0, 0, 45]) cube(4, center = true);
  *scale(2) cube();
  let (s = 3) cube(s);
}
intersection_for (a = [0:60:120]) rotate([0, 0, a]) cube([20, 4, 4], center = true);
intersection() { sphere(10); cube(15, center = true); }
color("red", 0.5) mirror([1, 0, 0]) multmatrix([[1, 0, 0, 5], [0, 1, 0, 0], [0, 0, 1, 0]]) cube();
rotate_extrude(angle = 270, $fn = 48) translate([10, 0]) circle(2);
linear_extrude(height = 10, twist = 90, slices = 20, scale = [0.5, 0.5], center = true) square(5, center = true);
polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]);
hull() { translate([0, 0, 0]) sphere(1); translate([5, 0, 0]) sphere(1); }
minkowski() { cube([10, 10, 1]); cylinder(r = 1, h = 1); }
projection(cut = true) translate([0, 0, -2]) sphere(5);
text("Hi \u263A", size = 5, font = "Liberation Sans:style=Bold", halign = "center");
assign(x = 1) cube(x);
echo(a = 1, "b", c = [1:2:5], d = undef, e = true, f = -0.5e-3, g = .25, h = 1.);
echo(let (a = 2, b = a * 3) [a, b], echo("side effect") 5, [each [1, 2], if (true) 3 else 4]);
for (i = [0:2]) for (j = [0:2]) if ((i + j) % 2 == 0) translate([i, j, 0] * 10) cube(2);
)";

struct Expect {
  const char* text;
  size_t statements;
  const char* diags;
};

TEST(Models, RealisticModelsParseWithoutDiagnostics) {
  const Expect models[] = {
      {kBoxWithLid, 16, ""},
      {kFunctionLibrary, 27, ""},
      {kStatements, 16, "2:1: warning: Can't open library 'missing_but_irrelevant.scad'.\n"}};
  for (const Expect& m : models) {
    ParseResult r = ParseText(m.text);
    EXPECT_EQ(r.diags, m.diags) << m.text;
    EXPECT_EQ(r.errors, 0);
    EXPECT_EQ(r.statements, m.statements) << r.dump;
  }
}

TEST(Models, SelectedTrees) {
  ParseResult lib = ParseText(kFunctionLibrary);
  EXPECT_NE(lib.dump.find("(function fib (n) (vec (lc-forc ((= i 0) (= a 0) (= b 1)) (< i n) "
                          "((= i (+ i 1)) (= t b) (= b (+ a b)) (= a t)) a)))\n"),
            std::string::npos);
  EXPECT_NE(lib.dump.find("(function neg_sq (x) (neg (^ x 2)))\n"), std::string::npos);
  EXPECT_NE(lib.dump.find("(function compose (f g) (function (x) (call f (call g x))))\n"),
            std::string::npos);
  EXPECT_NE(lib.dump.find("(function reverse (v) (vec (lc-for ((= i (range (- (call len v) 1) "
                          "(neg 1) 0))) (index v i))))\n"),
            std::string::npos);
  ParseResult st = ParseText(kStatements);
  // The `*` child is gone; the `!` and `#` ones keep their modifiers.
  EXPECT_NE(st.dump.find("(inst frame () (inst cube (5)) (inst sphere (3)) (inst mods:# cylinder "
                         "((= h 5) (= r 2))) (inst mods:! rotate ((vec 0 0 45)) (inst cube (4 "
                         "(= center true)))) (inst let ((= s 3)) (inst cube (s))))\n"),
            std::string::npos);
  EXPECT_NE(st.dump.find("(inst echo ((= a 1) \"b\" (= c (range 1 2 5)) (= d undef) (= e true) "
                         "(= f (neg 5e-04)) (= g 0.25) (= h 1)))\n"),
            std::string::npos);
}

}  // namespace
}  // namespace bspcsg::front::testing
