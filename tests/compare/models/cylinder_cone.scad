cylinder(h=10, r1=4, r2=1, $fn=20);
