// A plate with 150 drilled holes via one difference (perforated panel).
difference() {
  cube([150, 20, 3]);
  for (i = [0 : 149]) translate([i + 0.5, 10, -1]) cylinder(d = 0.6, h = 5, $fn = 12);
}
