// Rotated copies sharing an axis and coincident curved faces: three crossed cylinders
// (a "Steinmetz" tricylinder union), two identical spheres, and a sphere unioned with itself
// shifted by 1e-9 (below the grid step).
$fn = 24;
union() for (r = [[0, 0, 0], [90, 0, 0], [0, 90, 0]]) rotate(r) cylinder(h = 20, r = 3, center = true);
translate([30, 0, 0]) union() { sphere(5); sphere(5); }
translate([45, 0, 0]) union() { sphere(5); translate([1e-9, 0, 0]) sphere(5); }
translate([0, 30, 0]) intersection() { sphere(6); rotate([0, 0, 7.5]) sphere(6); }
