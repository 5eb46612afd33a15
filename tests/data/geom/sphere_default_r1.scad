sphere(1);
