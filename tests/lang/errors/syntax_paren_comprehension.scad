echo([(for (i = [1:2]) i)]);
