// import() of a mesh this test folder ships (a tetrahedron OFF and an ASCII STL cube),
// combined with native geometry.
difference() {
  scale(10) import("lib/tetra.off");
  translate([2, 2, 2]) cube(3);
}
translate([20, 0, 0]) union() {
  import("lib/cube.stl");
  translate([5, 5, 5]) sphere(3, $fn = 12);
}
