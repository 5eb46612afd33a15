// Huge coordinates: cubes at 1e6 and a large-radius cylinder; the grid is chosen from the box.
translate([1e6, 1e6, 0]) cube(100);
translate([-1e6, 0, 0]) cube([2e5, 10, 10]);
translate([0, 0, 1e6]) cylinder(r = 5e4, h = 1e3, $fn = 16);
