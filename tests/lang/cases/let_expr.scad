echo(let(a = 2, b = a * 3) [a, b]);
echo(let(a = 1) let(a = a + 1) a);
x = 10;
echo(let(x = x + 1) x, x);
