cylinder(h=2, r1=1, r2=0, $fn=5);
