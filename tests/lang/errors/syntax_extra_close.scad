echo(1));
