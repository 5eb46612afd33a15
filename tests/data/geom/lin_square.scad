linear_extrude(height=2) square([1,2]);
