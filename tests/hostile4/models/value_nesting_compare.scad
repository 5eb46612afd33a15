// A tail-recursive x = [x] nests a million levels; comparing two such values recursed once per
// level and overflowed the stack (SIGSEGV under the sanitizers, 8 million levels in release).
function nest(n, acc) = n == 0 ? acc : nest(n - 1, [acc]);
x = nest(999990, 1);
y = nest(999990, 1);
echo(x < y);
cube(1);
