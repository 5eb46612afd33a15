// A function that recurses without end (not a tail call).
function f(n) = n + f(n - 1);
echo(f(3));
