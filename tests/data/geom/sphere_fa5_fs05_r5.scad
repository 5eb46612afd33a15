sphere(5, $fa=5, $fs=0.5);
