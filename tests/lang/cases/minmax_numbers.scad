echo(min(3, 1, 2), max(3, 1, 2), min(5), max(-1), min(1, 0/0), max(0/0, 1), min(-0, 0));
