// Zero-volume piece next to a cube: dropped, as OpenSCAD does (an empty Nef polyhedron).
// Kernel regression test (was: the piece's planes labelled large cells; see repro/README.md).
polyhedron([[0, 0, 0], [10, 0, 0], [0, 10, 0]], [[0, 1, 2], [0, 2, 1]]);
translate([20, 0, 0]) cube(4);
