union() { cube([2,2,2]); translate([2,0,0]) cube([2,2,2]); translate([0,2,0]) cube([4,1,2]); }
