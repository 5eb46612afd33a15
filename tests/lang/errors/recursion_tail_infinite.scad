// A tail-recursive function that never reaches its base case.
function loop(n) = n < 0 ? n : loop(n + 1);
echo(loop(0));
