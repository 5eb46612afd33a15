sphere(1, $fn=5);
