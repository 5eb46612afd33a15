linear_extrude(height=10, twist=180) circle(2, $fn=8);
