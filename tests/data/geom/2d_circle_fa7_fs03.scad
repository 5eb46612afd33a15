circle(3, $fa=7, $fs=0.3);
