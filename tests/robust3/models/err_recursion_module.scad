// Recursion without a base case in a module that builds geometry.
module grow(n) { translate([0, 0, 1]) cube(1); grow(n + 1); }
grow(0);
