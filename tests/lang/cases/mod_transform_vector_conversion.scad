// OpenSCAD 2021.01 reads the vectors of translate/scale/mirror/rotate(v)/cube with its
// getVec3: a 3-vector's numbers are stored up to the first non-number (which fails, warned;
// the stored ones stay), a 2-vector converts silently (stored only when both are numbers).
// rotate(a = [...]) reads z, y, x through one variable: a non-number takes the angle before.
// An undefined cube/square size is the default, silently. The matrices: tests/data/eval/
// transform_conversions.scad.
rotate(a = 30, v = [1, undef]) cube(1);
rotate(a = 30, v = [undef, 1, 1]) cube(1);
rotate(a = 30, v = [1, 1, undef]) cube(1);
rotate(a = 30, v = [1, "x"]) cube(1);
rotate(a = 30, v = [1, 2, 3, 4]) cube(1);
rotate(a = 30, v = 5) cube(1);
rotate(a = "x", v = [1, undef, 0]) cube(1);
rotate(v = [1, 0, 0]) cube(1);
rotate() cube(1);
rotate(a = [1, "x", 0]) cube(1);
rotate(a = [undef, 1, 2]) cube(1);
rotate(a = [true, 10]) cube(1);
rotate(a = [1, 2, 3], v = undef) cube(1);
translate([1, undef]) cube(1);
translate([1, undef, 3]) cube(1);
scale([2, undef]) cube(1);
scale([2, 3, undef]) cube(1);
scale([2, undef, 3]) cube(1);
mirror([1, undef]) cube(1);
mirror([0, 1, undef]) cube(1);
cube(undef);
cube([2, undef, 3]);
cube([2, 3, "x"]);
square(undef);
square([2, undef]);
