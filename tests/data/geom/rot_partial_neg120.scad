rotate_extrude(angle=-120, $fn=9) translate([1,0]) square([1,2]);
