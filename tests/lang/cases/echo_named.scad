echo(a = 1, b = "two", c = [3]);
echo("pos", n = undef, 3);
echo();
