hull() { cube(1); translate([2,0,0]) sphere(1, $fn=8); }
