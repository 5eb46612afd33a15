minkowski() { difference() { square(6, center=true); square(4, center=true); } square(0.5, center=true); }
