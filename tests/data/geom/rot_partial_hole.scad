rotate_extrude(angle=135, $fn=16) difference() { translate([3,0]) circle(1, $fn=8); translate([3,0]) circle(0.5, $fn=6); }
