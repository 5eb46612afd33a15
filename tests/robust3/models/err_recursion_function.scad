// A function with a base case that is never reached.
function f(n) = n == 0 ? 0 : 1 + f(n + 2);
echo(f(1));
