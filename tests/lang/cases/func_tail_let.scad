function count(n, acc = 0) = let(m = n - 1) n == 0 ? acc : count(m, acc + 1);
echo(count(50000));
