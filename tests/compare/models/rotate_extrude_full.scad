rotate_extrude($fn=24) translate([5,0]) circle(r=1.5, $fn=12);
