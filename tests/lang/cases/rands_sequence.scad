a = rands(0, 1, 1, 123);
b = rands(0, 1, 1, 123);
echo(a == b, a);
echo(rands(-1, 1, 4, 99));
echo(rands(0, 100, 2.7, 5));
