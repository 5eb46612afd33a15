x = echo("in expr") 5;
echo(x);
y = echo(a = 1, "b") [1, 2];
echo(y);
z = echo("no body");
echo(z);
