sphere(0.5, $fn=7.5);
