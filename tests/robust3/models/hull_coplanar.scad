// hull() of coplanar points (a single triangle): OpenSCAD 2021.01 renders nothing for it,
// silently, and keeps the rest of the model.
hull() polyhedron([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]]);
translate([5, 0, 0]) cube(1);
