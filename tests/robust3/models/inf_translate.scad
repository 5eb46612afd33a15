// inf in a transform: OpenSCAD warns and drops the object; the cube beside it stays.
translate([1 / 0, 0, 0]) cube(5);
translate([10, 0, 0]) cube(2);
