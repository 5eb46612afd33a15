function f(x = echo("default evaluated") 1) = x;
echo(f());
echo(f(5));
