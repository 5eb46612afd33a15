sphere(2, $fn=3);
