// Deeply nested transforms with mirrors and negative scales (orientation must flip back).
module arm() { translate([2, 0, 0]) cube([6, 1, 1]); }
module level(n) {
  if (n > 0) rotate([0, 0, 15]) translate([0.5, 0, 0.25]) scale([1, 1, 1]) level(n - 1);
  else arm();
}
level(12);
mirror([1, 0, 0]) level(12);
scale([-1, 1, 1]) translate([0, 5, 0]) cube([3, 2, 1]);
scale([1, -1, -1]) translate([0, 10, 0]) cylinder(r = 2, h = 3, $fn = 10);
mirror([1, 1, 0]) mirror([0, 0, 1]) translate([8, 8, 0]) sphere(2, $fn = 12);
multmatrix([[-1, 0, 0, 20], [0, 1, 0, 0], [0, 0, 1, 0]]) cube(2);
