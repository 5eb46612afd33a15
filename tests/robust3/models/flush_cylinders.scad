// Flush curved cutters: a tube cut by a cylinder of exactly its height, a spoked wheel whose
// spokes end flush inside the rim, and a rotated (45°) plate with a flush rotated pocket — the
// coplanar faces after rotation are only equal if the same rounding happens on both sides.
$fn = 32;
difference() { cylinder(h = 10, r = 5); cylinder(h = 10, r = 3); }
translate([20, 0, 0]) union() {
  difference() { cylinder(h = 3, r = 8); translate([0, 0, -1]) cylinder(h = 5, r = 7); }
  for (a = [0 : 60 : 359]) rotate(a) translate([0, -0.5, 0]) cube([7.5, 1, 3]);
  cylinder(h = 3, r = 1.5);
}
translate([45, 0, 0]) difference() {
  rotate(45) cube([10, 10, 4]);
  rotate(45) translate([2, 2, 2]) cube([6, 6, 2]);
  rotate(45) translate([2, 2, -1]) cube([6, 1, 6]);
}
