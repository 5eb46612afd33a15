// surface(): a .dat matrix (comment and blank lines skipped), centred, and a boolean with it.
difference() {
  surface("surface_small.dat", center = true, convexity = 3);
  translate([0, 0, 4]) cube([1, 1, 4], center = true);
}
translate([5, 0, 0]) surface(file = "surface_small.dat");
