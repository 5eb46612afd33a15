// The classic z-fighting case: difference whose cutter faces are flush with the body.
difference() {
  cube([20, 20, 10]);
  translate([5, 5, 0]) cube([10, 10, 10]);     // flush top and bottom: a through hole
  translate([0, 0, 5]) cube([5, 20, 5]);       // flush with three faces: a step
  translate([15, 0, 0]) cube([5, 5, 10]);      // flush corner notch
}
translate([30, 0, 0]) intersection() { cube(10); translate([5, 0, 0]) cube(10); }
