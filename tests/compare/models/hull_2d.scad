linear_extrude(2) hull() { circle(1, $fn=10); translate([4,1]) square(1); }
