linear_extrude(10, slices=1e7) square(1);
