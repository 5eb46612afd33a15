for (v = [[1, 2], "s", 3, undef]) echo(v);
