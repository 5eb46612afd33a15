rotate_extrude(angle=100, $fn=10) translate([-3,0]) square([1,1]);
