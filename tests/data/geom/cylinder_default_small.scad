cylinder(h=1, r=0.3);
