// Print-in-place hinge: two leaves with interleaved knuckles and a pin.
leaf_w = 20; leaf_l = 30; t = 2; knuckle_r = 3; gap = 0.4; n_knuckles = 5;
$fn = 32;
kl = leaf_l / n_knuckles;
module knuckles(parity) {
  for (i = [0 : n_knuckles - 1]) if (i % 2 == parity)
    translate([0, i * kl + (parity == 0 ? 0 : gap / 2), 0])
      rotate([-90, 0, 0]) cylinder(r = knuckle_r, h = kl - gap / 2);
}
module leaf(side) {
  mirror([side, 0, 0]) translate([knuckle_r + gap, 0, -t / 2]) cube([leaf_w, leaf_l, t]);
}
difference() {
  union() { leaf(0); knuckles(0); }
  translate([0, -1, 0]) rotate([-90, 0, 0]) cylinder(r = knuckle_r + gap, h = leaf_l + 2, $fn = 32);
}
difference() {
  union() { leaf(1); knuckles(1); }
}
// pin through all knuckles
rotate([-90, 0, 0]) cylinder(r = 1.2, h = leaf_l);
