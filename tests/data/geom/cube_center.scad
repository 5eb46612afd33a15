cube(2, center=true);
