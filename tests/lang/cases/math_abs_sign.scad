echo(abs(-3), abs(3), abs(-0), abs(-1/0), sign(-2), sign(0), sign(5), sign(-0.0001), sign(0/0));
echo(abs("a"), sign([1]));
