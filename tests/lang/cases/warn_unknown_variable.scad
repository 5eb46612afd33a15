echo(nope);
a = [nope2, 1];
echo(a);
