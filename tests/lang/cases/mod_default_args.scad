module m(a, b = 2, c = a) echo(a, b, c);
m(1);
m(1, c = 5);
m(b = 7);
