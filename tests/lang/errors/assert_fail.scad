x = 2;
assert(x > 5, "x must exceed 5");
cube();
