// OpenSCAD 2021.01's argument resolution: extra positional arguments warn once per call and
// are never evaluated; a later argument replaces an earlier binding of the same parameter
// (named after positional warns, positional after named silently) and only the last one is
// evaluated; an argument no parameter names is still evaluated and visible in the body.
function g(a, b, c) = [a, b, c];
echo(g(echo("p1") 1, echo("p2") 2, echo("p3") 3, echo("p4") 4, echo("p5") 5));
echo(g(1, 2, 3, 4, 5, b = echo("named b") 9, q = echo("q") 1));
echo(g(echo("positional a") 1, a = echo("named a") 2));
echo(g(a = echo("named a") 2, echo("positional a") 1));
function k(a) = q;
echo(k(q = 5));
module m(a) echo(a = a, q = q);
m(q = 7, a = 1);
module pm(x) echo(x);
pm(parent_module(0));
cube(echo("size") 1, echo("center") true, echo("extra") 3, 4);
translate(v = echo("named v") [1, 2, 3], echo("positional v") [4, 5, 6]) echo("translated");
cube(1, q = echo("unknown q") 2, center = echo("center") true, size = echo("size again") 3);
hull(x = echo("hull x") 1) cube(1);
union(echo("union arg") 5) cube(1);
difference(q = echo("difference arg") 5) cube(1);
render(echo("render convexity") 1, echo("render extra") 2) cube(1);
color(echo("color c") "red", echo("color alpha") 0.5, echo("color extra") 3) cube(1);
