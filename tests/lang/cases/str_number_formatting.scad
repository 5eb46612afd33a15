echo(str(1.0), str(0.5), str(1e6), str(123456.7), str(-0.0000012345), str(2/3));
