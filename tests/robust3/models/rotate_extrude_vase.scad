// Vase from a rotate_extrude profile polygon, plus a partial-angle torus segment.
profile = [[0, 0], [20, 0], [22, 5], [18, 25], [12, 40], [14, 50], [12, 50], [10, 40], [16, 25], [20, 5], [0, 2]];
rotate_extrude($fn = 48) polygon(profile);
translate([60, 0, 0]) rotate_extrude(angle = 270, $fn = 36) translate([15, 0]) circle(r = 4, $fn = 16);
