linear_extrude(height=3) square([4,6], center=true);
