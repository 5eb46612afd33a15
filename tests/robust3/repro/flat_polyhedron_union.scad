// Kernel bug: a closed but zero-volume mesh (two back-to-back triangles) unioned with a cube.
// Expected: the cube alone (volume 64). Got: a 960-volume box.
polyhedron([[0, 0, 0], [10, 0, 0], [0, 10, 0]], [[0, 1, 2], [0, 2, 1]]);
translate([20, 0, 0]) cube(4);
