// Kernel bug: subtracting a zero-volume closed mesh (a flat tetrahedron fan) from a cube.
// Expected: the cube (volume 1000). Got: see README.md.
difference() {
  cube(10);
  polyhedron([[0, 0, 5], [10, 0, 5], [0, 10, 5], [3, 3, 5]], [[0, 1, 3], [1, 2, 3], [2, 0, 3], [0, 2, 1]]);
}
