// Kernel bug: a cube 1e-20 thick (flat once snapped) next to a cube. Expected: volume 64 (+1e-19).
// Got: 64.0000477, a 5x5 slab one grid step (1.9e-6) thick appears.
cube([1e-20, 5, 5]);
translate([20, 0, 0]) cube(4);
