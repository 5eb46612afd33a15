lib_var = 7;
function twice(x) = 2 * x * lib_var / 7;
module peg(h = 3) cylinder(h = h, r = 1, $fn = 6);
echo("never printed");
