sphere(7, $fn=24);
