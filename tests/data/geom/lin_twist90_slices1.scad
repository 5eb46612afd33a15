linear_extrude(height=2, twist=90, slices=1) square([1,2]);
