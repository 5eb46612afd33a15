// Fold/kernel: one object at 1e300 makes the grid step so coarse that the unit cube at the
// origin vanishes: "error: geometry error: mesh has no faces with area", no file:line:col.
// (A limit on coordinates is fine, but the message should name it and the object.)
translate([1e300, 0, 0]) cube(1);
cube(1);
