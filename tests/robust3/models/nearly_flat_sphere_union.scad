// Zero-volume piece next to a cube: dropped, as OpenSCAD does (an empty Nef polyhedron).
// Kernel regression test (was: the piece's planes labelled large cells; see repro/README.md).
scale([1, 1, 1e-9]) sphere(5, $fn = 16);
translate([20, 0, 0]) cube(4);
