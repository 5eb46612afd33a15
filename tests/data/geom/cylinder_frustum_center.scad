cylinder(h=3, r1=2, r2=1, center=true, $fa=10, $fs=0.5);
