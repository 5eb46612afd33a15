echo(rands(0, 1, 2, 42));
echo(rands(0, 10, 3, 1));
echo(rands(5, 5, 3, 7), rands(10, 0, 2, 42), rands(0, 1, 0, 3));
echo(len(rands(0, 1, 5)));
