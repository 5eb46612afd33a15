module m(a) echo(a);
m(1, 2);
m(z = 3);
m($extra = 4);
