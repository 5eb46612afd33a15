// Lattice: a sphere intersected with crossed bars (intersection_for and intersection).
$fn = 24;
intersection() {
  sphere(15);
  union() for (i = [-12 : 4 : 12]) {
    translate([i, 0, 0]) cube([1.5, 40, 40], center = true);
    translate([0, i, 0]) cube([40, 1.5, 40], center = true);
  }
}
translate([40, 0, 0]) intersection_for(a = [0, 60, 120]) rotate([0, 0, a]) cube([20, 10, 10], center = true);
