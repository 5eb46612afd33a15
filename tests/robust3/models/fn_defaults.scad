// Modules with $fn/$fa/$fs defaults, overridden per call and inherited by children.
module knob($fn = 8) { cylinder(r = 5, h = 3); translate([0, 0, 3]) sphere(3); }
module fine() { $fa = 4; $fs = 0.5; children(); }
knob();
translate([15, 0, 0]) knob($fn = 30);
translate([30, 0, 0]) fine() { cylinder(r = 4, h = 6); }
translate([45, 0, 0]) cylinder(r = 4, h = 6, $fa = 30, $fs = 2);
