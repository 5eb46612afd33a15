cylinder(h=4, r=4, $fa=1, $fs=1.5);
