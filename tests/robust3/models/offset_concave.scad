// offset() on a concave L: chamfered delta, closing (grow then shrink) and opening (shrink then grow).
module L() polygon([[0, 0], [20, 0], [20, 5], [5, 5], [5, 20], [0, 20]]);
linear_extrude(2) offset(delta = 2, chamfer = true) L();
translate([30, 0, 0]) linear_extrude(2) offset(r = -2, $fn = 16) offset(delta = 2) L();
translate([60, 0, 0]) linear_extrude(2) offset(r = 1, $fn = 16) offset(r = -1, $fn = 16) L();
