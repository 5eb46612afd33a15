linear_extrude(height=2, twist=30, slices=2, scale=[0.5, 0]) square([1,2]);
