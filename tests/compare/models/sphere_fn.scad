sphere(r=5, $fn=24);
