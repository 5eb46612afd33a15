r = [0:1/0];
echo(r);
echo(r[2]);
