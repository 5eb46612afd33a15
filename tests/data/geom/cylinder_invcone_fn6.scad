cylinder(h=2, r1=0, r2=2, $fn=6);
