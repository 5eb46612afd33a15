module m() for (i = [0:$children - 1]) echo(i);
m();
