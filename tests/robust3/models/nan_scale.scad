// NaN in a transform: OpenSCAD warns and drops the object; the cube beside it stays.
scale([0 / 0, 1, 1]) cube(5);
translate([10, 0, 0]) cube(2);
