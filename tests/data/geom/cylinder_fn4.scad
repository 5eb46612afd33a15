cylinder(h=2, r=1, $fn=4);
