// args: -D x=1 -D x=2
echo(x);
