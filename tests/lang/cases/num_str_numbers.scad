echo(str(1/3), str(1e20), str(1e-7), str(123456789));
echo(str(0.1, 0.2), str(-1.5));
