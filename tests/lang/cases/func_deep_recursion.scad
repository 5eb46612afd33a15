function depth(n) = n == 0 ? 0 : 1 + depth(n - 1);
echo(depth(1000), depth(3000));
