echo(pow(2, 10), pow(2, 0.5), pow(-8, 1/3), pow(0, 0), pow(10, -3), pow(2, 1024));
echo(pow(2), pow("a", 2));
