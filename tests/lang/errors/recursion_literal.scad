// A function literal recursing through its own variable.
f = function(n) 1 + f(n + 1);
echo(f(0));
