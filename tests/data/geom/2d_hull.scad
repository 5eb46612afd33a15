hull() { circle(1, $fn=6); translate([3,1]) square(1); }
