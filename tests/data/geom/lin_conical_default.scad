linear_extrude(height=5, twist=60, scale=1.5) circle(3);
