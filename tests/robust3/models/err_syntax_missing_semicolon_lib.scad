// Syntax error in the middle of a realistic file.
width = 10
height = 20;
cube([width, height, 1]);
