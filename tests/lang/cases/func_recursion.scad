function fact(n) = n <= 1 ? 1 : n * fact(n - 1);
function fib(n) = n < 2 ? n : fib(n - 1) + fib(n - 2);
echo(fact(0), fact(5), fact(10), fact(20), fib(15));
