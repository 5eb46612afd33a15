linear_extrude(height=6, scale=[0.5,2]) circle(r=2, $fn=12);
