linear_extrude(height=5, twist=100, scale=0.4, $fs=0.5) square(2);
