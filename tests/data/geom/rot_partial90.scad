rotate_extrude(angle=90, $fn=8) translate([1,0]) square([1,2]);
