sphere(3, $fa=30, $fs=1);
