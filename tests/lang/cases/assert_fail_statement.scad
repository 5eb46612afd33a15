echo("before");
x = 3;
assert(x > 5, "too small");
echo("after");
