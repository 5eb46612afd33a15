// Parametric electronics enclosure: rounded box, lid with lip, four screw bosses.
// (Thingiverse-style "customizable project box".)
/* [Box] */
width = 60;   // [20:200]
depth = 40;
height = 25;
wall = 2;
corner_r = 4;
/* [Screws] */
screw_d = 3;
boss_d = 7;
$fn = 24;

module rounded_rect(w, d, r) {
  hull() for (x = [r, w - r], y = [r, d - r]) translate([x, y]) circle(r);
}
module shell(w, d, h, r) linear_extrude(h) rounded_rect(w, d, r);

module boss_positions() {
  for (x = [corner_r + 1, width - corner_r - 1], y = [corner_r + 1, depth - corner_r - 1])
    translate([x, y, 0]) children();
}

module box() {
  difference() {
    shell(width, depth, height, corner_r);
    translate([wall, wall, wall]) shell(width - 2 * wall, depth - 2 * wall, height, corner_r - wall);
  }
  boss_positions() difference() {
    cylinder(d = boss_d, h = height - 3);
    cylinder(d = screw_d, h = height);
  }
}

module lid() {
  difference() {
    union() {
      shell(width, depth, wall, corner_r);
      translate([wall + 0.2, wall + 0.2, wall])
        difference() {
          shell(width - 2 * wall - 0.4, depth - 2 * wall - 0.4, 2, corner_r - wall);
          translate([1, 1, -1]) shell(width - 2 * wall - 2.4, depth - 2 * wall - 2.4, 4, 1);
        }
    }
    boss_positions() translate([0, 0, -1]) cylinder(d = screw_d + 0.4, h = wall + 2);
  }
}

box();
translate([0, depth + 10, 0]) lid();
