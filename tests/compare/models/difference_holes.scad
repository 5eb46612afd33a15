difference() { cube(10, center=true); for (a=[0,90]) rotate([0,a,0]) cylinder(h=12, r=3, center=true, $fn=24); rotate([90,0,0]) cylinder(h=12, r=3, center=true, $fn=24); }
