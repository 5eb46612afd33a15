// Rounded box by minkowski with a sphere, hollowed by a smaller rounded box.
r = 2;
module rbox(s, r) minkowski() { cube([s[0] - 2 * r, s[1] - 2 * r, s[2] - 2 * r], center = true); sphere(r, $fn = 16); }
difference() {
  rbox([40, 30, 20], r);
  rbox([36, 26, 16], r - 1);
  translate([0, 0, 10]) cube([50, 40, 6], center = true);
}
