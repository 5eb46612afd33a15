linear_extrude(height=2, twist=20, slices=3) union() { circle(1, $fn=8); translate([1,0]) circle(1, $fn=8); }
