minkowski() { cube([2,1,1]); sphere(0.5, $fn=8); }
