assert(true);
assert(1 == 1, "fine");
echo(assert(2 > 1) "after assert");
x = assert(true, "ok") 5;
echo(x);
