// Local library for include/use tests: modules, functions, a top-level variable and geometry.
lib_wall = 1.5;
function lib_sum(v) = len(v) == 0 ? 0 : v[0] + lib_sum([for (i = [1 : 1 : len(v) - 1]) v[i]]);
function lib_scale_pts(pts, s) = [for (p = pts) p * s];
module lib_tube(r, h, wall = lib_wall) {
  difference() { cylinder(r = r, h = h); translate([0, 0, -1]) cylinder(r = r - wall, h = h + 2); }
}
module lib_array(n, step) { for (i = [0 : n - 1]) translate([i * step, 0, 0]) children(); }
// Top-level geometry: emitted by include<>, ignored by use<>.
cube(1);
