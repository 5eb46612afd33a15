// Each string is within kMaxStringBytes (32 MiB), but a list of a million of them grew without
// bound (6 GB after 30 s).
function dbl(s, n) = n == 0 ? s : dbl(str(s, s), n - 1);
big = dbl("abcdefgh", 22);
x = [for (i = [0:999998]) str(big, i)];
echo(len(x));
cube(1);
