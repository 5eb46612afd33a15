echo(a);
a = 1;
