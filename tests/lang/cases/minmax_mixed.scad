echo(max(1, 2, "3"), min(1, undef), max([1, "a", 3]), min([[1], [0, 5]]), max(true, false));
