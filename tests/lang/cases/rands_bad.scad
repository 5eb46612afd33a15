echo(rands(0, 1), rands("a", 1, 2), rands(0, 1, -1, 3));
