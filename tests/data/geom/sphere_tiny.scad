sphere(1e-7);
