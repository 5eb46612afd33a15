mirror([1,0,0]) scale([2,1,0.5]) translate([1,0,0]) sphere(2, $fn=16);
