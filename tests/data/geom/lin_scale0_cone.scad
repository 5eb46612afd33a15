linear_extrude(height=3, scale=0) circle(1, $fn=7);
