// Coincident faces: a 3x3x2 block of unit cubes sharing faces, unioned (must be one 3x3x2 box),
// plus cubes sharing only an edge.
for (x = [0 : 2], y = [0 : 2], z = [0 : 1]) translate([x, y, z]) cube(1);
translate([5, 0, 0]) cube(2);
translate([7, 2, 0]) cube(2);
