function f(a b) = a;
echo(f(1));
