rotate_extrude(angle=270, $fn=24) translate([3,0]) square([2,4]);
