hull() { sphere(1, $fn=12); translate([5,0,0]) sphere(2, $fn=12); translate([0,5,3]) cube(1); }
