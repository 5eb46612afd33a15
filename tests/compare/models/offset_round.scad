linear_extrude(1) offset(r=1, $fn=16) square([5,3]);
