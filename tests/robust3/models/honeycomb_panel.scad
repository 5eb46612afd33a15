// Honeycomb panel: a plate with a hexagonal hole pattern cut by a for() grid.
w = 60; h = 40; t = 3; cell = 6; wall = 1.2;
dx = cell + wall; dy = (cell + wall) * sqrt(3) / 2;
difference() {
  cube([w, h, t]);
  intersection() {
    translate([3, 3, -1]) cube([w - 6, h - 6, t + 2]);
    for (j = [0 : h / dy], i = [0 : w / dx])
      translate([i * dx + (j % 2) * dx / 2, j * dy, -1])
        cylinder(d = cell / cos(30), h = t + 2, $fn = 6);
  }
}
