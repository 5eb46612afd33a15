linear_extrude(height=3) circle(5, $fn=16);
