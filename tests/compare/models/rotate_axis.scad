rotate(a=33, v=[1,1,0]) cube(3, center=true);
