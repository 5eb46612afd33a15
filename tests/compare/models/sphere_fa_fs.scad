sphere(r=10, $fa=10, $fs=1);
