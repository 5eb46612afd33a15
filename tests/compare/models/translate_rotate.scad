translate([1,2,3]) rotate([30,45,60]) cube([2,3,4]);
