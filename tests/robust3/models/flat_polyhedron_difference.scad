// Zero-volume piece next to a cube: dropped, as OpenSCAD does (an empty Nef polyhedron).
// Kernel regression test (was: the piece's planes labelled large cells; see repro/README.md).
difference() {
  cube(10);
  polyhedron([[0, 0, 5], [10, 0, 5], [0, 10, 5], [3, 3, 5]], [[0, 1, 3], [1, 2, 3], [2, 0, 3], [0, 2, 1]]);
}
