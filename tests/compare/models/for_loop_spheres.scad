for (i=[0:4]) translate([i*1.5,0,0]) sphere(1, $fn=12);
