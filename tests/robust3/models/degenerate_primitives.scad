// Zero-size and degenerate primitives mixed with one real cube: only the cube survives.
cube(0);
sphere(0);
cylinder(r = 0, h = 5);
cylinder(r = 3, h = 0);
scale([1, 1, 0]) sphere(5);
cube([10, 0, 10]);
linear_extrude(0) square(4);
translate([20, 0, 0]) cube(4);
circle(0);
polygon([]);
