sphere(1, $fn=1);
