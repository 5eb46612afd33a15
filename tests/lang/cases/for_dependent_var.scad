for (i = [1:3], j = [1:i]) echo(i, j);
