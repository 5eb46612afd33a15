function f(x) = x + y;
echo(f(1));
echo(f(2));
