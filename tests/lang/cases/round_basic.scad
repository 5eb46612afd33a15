echo(round(2.5), round(-2.5), round(2.4), round(-2.6), round(0.5), round(-0.5), round(1e20));
echo(floor(2.7), floor(-2.2), ceil(2.1), ceil(-2.9), floor(5), ceil(-0.5));
echo(round(1/0), floor(0/0), ceil(-1/0));
