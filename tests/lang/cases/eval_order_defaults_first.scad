// OpenSCAD 2021.01 evaluates a user function's or module's defaults (all of them, in order)
// before its arguments, whatever was given.
function f(a = echo("default a") 1, b = echo("default b") 2, c = echo("default c") 3) = a + b + c;
echo(f(b = echo("given b") 5));
echo(f(echo("given a") 7));
module m(x = echo("module default x") 1, y = echo("module default y") 2) echo(x = x, y = y);
m(y = echo("given y") 4);
g = function(p = echo("literal default p") 1, q = echo("literal default q") 2) p + q;
echo(g(q = echo("given q") 3));
// A tail call binds its callee's defaults before the arguments too.
function t(n, acc = echo("default acc") 0) = n == 0 ? acc : t(echo("arg n") n - 1, acc + 1);
echo(t(2, 0));
