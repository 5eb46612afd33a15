rotate_extrude() translate([5,0]) circle(1, $fs=0.5);
