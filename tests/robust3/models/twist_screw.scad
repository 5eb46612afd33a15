// Twisted extrusion "screw" with a rounded head, plus a tapered scaled extrusion.
$fn = 40;
union() {
  linear_extrude(height = 20, twist = -720, slices = 60)
    translate([0.6, 0]) circle(r = 3);
  translate([0, 0, 20]) cylinder(r1 = 5, r2 = 3, h = 3);
}
translate([15, 0, 0])
  linear_extrude(height = 15, twist = 90, scale = 0.5, slices = 20)
    square(8, center = true);
