hull() { cylinder(h=1, r=1, $fn=6); translate([0,3,2]) cylinder(h=1, r=0.5, $fn=5); }
