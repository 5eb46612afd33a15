function h(a) = a;
echo(h(1, 2));
echo(h(b = 3));
echo(h(1, a = 2));
