// args: -D x=5
echo(x, x * 2);
