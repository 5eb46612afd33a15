// Cones with r1=0 / r2=0 (apex vertices), a double cone, and a union meeting at an apex.
$fn = 30;
cylinder(r1 = 0, r2 = 5, h = 8);
translate([15, 0, 0]) cylinder(r1 = 5, r2 = 0, h = 8);
translate([30, 0, 0]) { cylinder(r1 = 4, r2 = 0, h = 5); mirror([0, 0, 1]) cylinder(r1 = 4, r2 = 0, h = 5); }
translate([45, 0, 0]) difference() { cylinder(d1 = 10, d2 = 0, h = 10); translate([0, 0, -1]) cylinder(r1 = 3, r2 = 0, h = 6); }
