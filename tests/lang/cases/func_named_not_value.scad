function f(x) = x + 1;
echo(f(1));
echo(f);
