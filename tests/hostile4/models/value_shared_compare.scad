// y = [x, x] sixty times is 2^60 elements sharing a few bytes: comparing it walked every
// element (a hang).
function f(n) = n == 0 ? [1] : let(y = f(n - 1)) [y, y];
x = f(60);
echo(x == x);
cube(1);
