offset(r=0.5) square([3,1]);
