linear_extrude(height=2, scale=[1,3], $fn=4) circle(1, $fn=5);
