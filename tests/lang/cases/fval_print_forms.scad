echo(function(x) x ? -x : !x);
echo(function(v) [for (i = [0:len(v) - 1]) if (v[i] > 0) v[i] * 2]);
echo(function(a, b = [1, "s"]) let(c = a + b) c[0]);
echo(function() [each [1, 2], for (i = [1:3]) i]);
echo(function(x) x.y + x[0] % 2 ^ 3);
echo(function(x) assert(x > 0, "pos") echo("hi") x);
echo(function(f) f(1)(2));
