cube(10);
translate([1, 2, 3]) sphere(4