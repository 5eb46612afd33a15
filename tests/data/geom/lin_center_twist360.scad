linear_extrude(height=6, center=true, twist=360, $fn=6) translate([1,0]) circle(0.5, $fn=6);
