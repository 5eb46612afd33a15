linear_extrude(height=4, twist=-45, slices=5, scale=0.5) circle(3, $fn=8);
