minkowski() { square([3,1]); circle(0.5, $fn=8); }
