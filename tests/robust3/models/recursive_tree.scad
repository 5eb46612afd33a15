// Recursive fractal tree (each branch a cylinder, recursion depth as base case).
module branch(len, r, depth) {
  cylinder(h = len, r1 = r, r2 = r * 0.7, $fn = 8);
  if (depth > 0)
    translate([0, 0, len * 0.95])
      for (a = [0, 120, 240])
        rotate([0, 0, a]) rotate([35, 0, 0]) branch(len * 0.7, r * 0.7, depth - 1);
}
branch(20, 2, 3);
