cylinder(h=8, r1=5, r2=0, center=true, $fn=16);
