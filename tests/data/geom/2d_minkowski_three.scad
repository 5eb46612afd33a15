minkowski() { square(1); circle(0.3, $fn=6); polygon([[0,0],[1,0],[0,1]]); }
