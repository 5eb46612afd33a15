offset(delta=0.5, chamfer=true) square(2);
