sphere(1, $fn=6);
