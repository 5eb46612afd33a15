rotate_extrude(angle=270) translate([3,0]) circle(1, $fn=6);
