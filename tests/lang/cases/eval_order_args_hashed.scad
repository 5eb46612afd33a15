// OpenSCAD 2021.01 binds all arguments first and evaluates the bindings in the iteration order
// of its std::unordered_map (libstdc++): reverse order for a few names, mixed for many.
function f(a, b, c, d, e, f, g, h, i, j, k, l, m, n, o) = 0;
x = f(echo("a") 1, echo("b") 1, echo("c") 1, echo("d") 1, echo("e") 1, echo("f") 1, echo("g") 1,
      echo("h") 1, echo("i") 1, echo("j") 1, echo("k") 1, echo("l") 1, echo("m") 1, echo("n") 1,
      echo("o") 1);
function g(a, b, c) = [a, b, c];
echo(g(c = echo("c") 1, a = echo("a") 2, b = echo("b") 3));
function h(width, height, depth, radius, center) = 0;
y = h(echo("width") 1, echo("height") 1, echo("depth") 1, echo("radius") 1, echo("center") 1);
module mod(a, b) echo(a = a, b = b, q = q, fn = $fn);
mod($fn = echo("$fn") 3, b = echo("b") 1, q = echo("q") 2, echo("a") 3);
cylinder(h = echo("h") 1, r1 = echo("r1") 1, r2 = echo("r2") 2, center = echo("center") true,
         $fa = echo("$fa") 12, $fs = echo("$fs") 2);
rotate(a = echo("rotate a") 30, v = echo("rotate v") [0, 0, 1]) cube(1);
