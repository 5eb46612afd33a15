intersection() { square(2); translate([1,1]) circle(1.5, $fn=10); square([3, 1.5]); }
