color("red") cube(2); color("blue") translate([1,1,1]) cube(2);
