x = 1;
echo(foo(x));
echo(bar());
