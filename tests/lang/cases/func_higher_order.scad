function map(f, v) = [for (x = v) f(x)];
function filter(p, v) = [for (x = v) if (p(x)) x];
function fold(f, acc, v, i = 0) = i >= len(v) ? acc : fold(f, f(acc, v[i]), v, i + 1);
v = [1, 2, 3, 4, 5, 6];
echo(map(function(x) x * 10, v));
echo(filter(function(x) x % 2 == 0, v));
echo(fold(function(a, b) a + b, 0, v));
