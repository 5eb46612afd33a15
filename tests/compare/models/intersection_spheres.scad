intersection() { sphere(5, $fn=30); translate([3,0,0]) sphere(5, $fn=30); }
