// Negative sizes: OpenSCAD 2021.01 renders nothing for them, silently (no error, no warning).
cylinder(r = -1, h = 5);
cube([-1, 2, 3]);
sphere(-2);
linear_extrude(height = -5) square(3);
translate([10, 0, 0]) cube(1);
