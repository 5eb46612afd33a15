for (i = [0:1], j = ["a", "b"]) echo(i, j);
