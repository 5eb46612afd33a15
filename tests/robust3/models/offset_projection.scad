// 2D work: offset (r, delta, chamfer), projection cut and shadow, extruded back to 3D.
$fn = 24;
module shape() { difference() { square([20, 12]); translate([10, 6]) circle(3); } }
linear_extrude(2) offset(r = 2) shape();
translate([30, 0, 0]) linear_extrude(2) offset(delta = -1) shape();
translate([60, 0, 0]) linear_extrude(2) offset(delta = 1.5, chamfer = true) shape();
translate([0, 30, 0]) linear_extrude(3) projection(cut = true) translate([0, 0, -2]) rotate([20, 0, 0]) cube([10, 10, 10]);
translate([30, 30, 0]) linear_extrude(3) projection() rotate([45, 45, 0]) cube(8, center = true);
