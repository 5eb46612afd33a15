a = 1;
s = "never closed;
echo(s);
