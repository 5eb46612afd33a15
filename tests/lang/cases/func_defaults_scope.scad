d = 5;
function f(a, b = d) = [a, b];
function g(a, c = a + 1) = c;
echo(f(1));
echo(g(1));
