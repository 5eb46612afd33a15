// Numbers in the .csg text: node parameters as a C++ stream prints them (1e+09, 1e-05, exact
// ties to even: 1234565 is 1.23456e+06), multmatrix entries and polygon points as values
// (1e+9, 0.00001, 1.23457e+6).
cube([1e9, 1e-5, 1234565]);
square([1e9, 0.000012345650]);
circle(1e-5, $fn = 1e9, $fa = 1e-5, $fs = 1e9);
cylinder(h = 1e-5, r1 = 1e9, r2 = 1e-5, $fn = 3);
linear_extrude(height = 1e9, twist = 1e-5, slices = 1e9, scale = [1e9, 1e-5]) square(1);
linear_extrude(height = 2, slices = 3, scale = 1e-5) square(1);
rotate_extrude(angle = 1e-5, convexity = 1e9) translate([1, 0]) square(1);
offset(delta = 1e-5) square(1);
offset(delta = 1e9, chamfer = true) square(1);
offset(r = 1234565) square(1);
color([1e-5, 0.1, 0.2], 1e-5) cube(1);
resize([1e9, 1e-5, 3]) cube(1);
polygon([[1e-5, 2], [1e9, 0], [0, 1234565]]);
polyhedron([[0, 0, 0], [1e-5, 0, 0], [0, 1e9, 0], [0, 0, 1]], [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]);
multmatrix([[1e-5, 0, 0, 1e9], [0, 1, 0, 1234565], [0, 0, 1, 0]]) cube(1);
text("a", size = 1e-5, spacing = 1e9);
