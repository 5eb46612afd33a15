color([0.2,0.4,0.8]) cube(10);
color([0.8,0.1,0.1]) translate([10,0,0]) cube([10,5,3]);
