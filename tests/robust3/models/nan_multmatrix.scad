// NaN and undef inside multmatrix and rotate.
multmatrix([[1, 0, 0, 0], [0, 0 / 0, 0, 0], [0, 0, 1, 0]]) cube(3);
rotate([0, 1 / 0, 0]) cube(3);
translate([10, 0, 0]) cube(2);
