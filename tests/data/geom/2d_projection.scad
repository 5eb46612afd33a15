projection() rotate([30,20,0]) cube([1,2,3]);
