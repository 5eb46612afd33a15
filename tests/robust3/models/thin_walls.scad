// Thin walls: a 0.01-thick cup and a 0.001 fin on a block.
difference() { cube([20, 20, 10]); translate([0.01, 0.01, 0.01]) cube([19.98, 19.98, 10]); }
translate([30, 0, 0]) { cube([10, 10, 2]); translate([5, 0, 2]) cube([0.001, 10, 5]); }
