function sum(n, acc = 0) = n == 0 ? acc : sum(n - 1, acc + n);
echo(sum(100), sum(100000));
