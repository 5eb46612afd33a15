echo(tan(0), tan(30), tan(45), tan(60), tan(90), tan(135), tan(180), tan(-45), tan(270), tan(225));
