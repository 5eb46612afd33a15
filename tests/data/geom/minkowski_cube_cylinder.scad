minkowski() { cube(1, center=true); cylinder(h=1, r=1, $fn=6); }
