sq = function(x) x * x;
echo(sq(5), sq([1, 2]) , (function(x) x + 1)(2));
add = function(a, b = 10) a + b;
echo(add(1), add(1, 2), add(b = 1, a = 2));
