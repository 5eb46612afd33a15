linear_extrude(height=1, scale=[0.5, 2], slices=2) offset(r=0.5, $fn=8) square(1);
