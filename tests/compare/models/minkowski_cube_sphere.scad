minkowski() { cube([4,3,2]); sphere(0.5, $fn=8); }
