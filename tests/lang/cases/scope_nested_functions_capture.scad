function outer(a) = let(inner = function(b) a + b) inner(10);
echo(outer(1), outer(5));
