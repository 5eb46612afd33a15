x = 1;
y = 1e400;
echo(y);
