// Kernel bug: a sphere squashed to 1e-9 (flat once snapped to the grid) unioned with a cube.
// Expected: the cube alone (volume 64, the squashed sphere has ~5e-7). Got: ~294.
scale([1, 1, 1e-9]) sphere(5, $fn = 16);
translate([20, 0, 0]) cube(4);
