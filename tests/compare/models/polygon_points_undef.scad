// polygon(points = undef) is an empty polygon in OpenSCAD 2021.01 (no error, no warning); the
// cube is what remains.
linear_extrude(1) polygon(points = undef);
cube(1);
