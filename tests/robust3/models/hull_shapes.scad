// Hull-based shapes: a capsule, a tapered hook and a 2D hull extrusion.
$fn = 20;
hull() { sphere(5); translate([20, 0, 0]) sphere(3); }
translate([0, 20, 0]) hull() {
  cube([10, 10, 2]);
  translate([5, 5, 15]) cylinder(r = 1, h = 1);
}
translate([30, 20, 0]) linear_extrude(4) hull() { circle(4); translate([15, 5]) square(3); translate([5, 12]) circle(1); }
