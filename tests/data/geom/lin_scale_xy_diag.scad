linear_extrude(height=5, scale=[2, 0.5]) square([2,1], center=true);
