linear_extrude(height=5, center=true) circle(r=3, $fn=30);
