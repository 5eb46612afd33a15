echo(sin(1), cos(1), tan(1), sin(10), cos(89), sin(0.5), cos(179.5), tan(89.9));
echo(sin(PI), cos(PI));
