function g(x, y) = x - y;
echo(g(y = 1, x = 10), g(5, y = 2), g(x = 3), g(y = 3));
