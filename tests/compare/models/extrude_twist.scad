linear_extrude(height=10, twist=90, slices=10) square(4, center=true);
