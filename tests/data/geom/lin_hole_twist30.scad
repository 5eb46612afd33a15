linear_extrude(height=2, twist=30) difference() { square(4, center=true); square(2, center=true); }
