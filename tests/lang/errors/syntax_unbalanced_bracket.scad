v = [1, 2,
     3;
echo(v);
