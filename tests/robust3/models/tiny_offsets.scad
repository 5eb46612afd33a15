// Features near the grid step: cubes offset by 1e-7, a 1e-6 gap, a 1e-5 sliver.
union() {
  cube(10);
  translate([1e-7, 1e-7, 1e-7]) cube(10);
}
translate([10 + 1e-6, 0, 0]) cube(10);
difference() { translate([25, 0, 0]) cube(10); translate([25 + 1e-5, -1, -1]) cube([9.99998, 12, 12]); }
