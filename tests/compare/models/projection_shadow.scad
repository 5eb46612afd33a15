linear_extrude(1) projection() rotate([45,0,0]) cube(3);
