difference() { square(4, center=true); circle(1, $fn=6); }
