rotate_extrude($fn=12) translate([2,0]) circle(1, $fn=8);
