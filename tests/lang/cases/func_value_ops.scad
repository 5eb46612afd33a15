f = function(x) x;
g = f;
echo(f == g, f == f, f != g);
echo(f + 1);
