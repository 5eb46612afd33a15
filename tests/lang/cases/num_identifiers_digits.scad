2x = 3;
1e = 4;
echo(2x, 1e, 2x * 1e);
