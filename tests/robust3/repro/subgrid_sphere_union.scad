// Kernel/fold bug: a solid far below the grid step (all its vertices snap to one point) next to
// a cube. Expected: the cube (volume 64), as a lone scale(1e-20) sphere(5) builds fine. Got:
// "error: geometry error: mesh has no faces with area" with no file:line:col, exit 1.
scale(1e-20) sphere(5);
translate([20, 0, 0]) cube(4);
