x = true ? 1;
echo(x);
