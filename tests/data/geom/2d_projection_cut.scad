projection(cut=true) translate([0,0,-1]) cylinder(h=2, r1=2, r2=1, $fn=8);
