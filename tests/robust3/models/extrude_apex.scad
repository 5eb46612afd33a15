// linear_extrude to a point (scale=0), to an edge (scale=[1,0]), twisted to a point, centred with
// an anisotropic scale; rotate_extrude of a triangle touching the axis (partial and full).
linear_extrude(height = 10, scale = 0) circle(5, $fn = 20);
translate([20, 0, 0]) linear_extrude(height = 10, scale = [1, 0]) square(6, center = true);
translate([40, 0, 0]) linear_extrude(height = 10, scale = 0, twist = 90, slices = 5) square(6, center = true);
translate([0, 20, 0]) linear_extrude(height = 5, center = true, scale = [2, 0.5]) circle(3, $fn = 12);
translate([20, 20, 0]) rotate_extrude(angle = 90, $fn = 12) polygon([[0, 0], [4, 0], [0, 4]]);
translate([40, 20, 0]) rotate_extrude($fn = 12) polygon([[0, 0], [4, 0], [0, 4]]);
