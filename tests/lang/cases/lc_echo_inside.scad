echo([for (i = [1:3]) echo(i) i * 2]);
