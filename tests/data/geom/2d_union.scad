union() { circle(1, $fn=8); translate([1,0]) circle(1, $fn=8); }
