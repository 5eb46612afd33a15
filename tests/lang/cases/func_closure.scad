function adder(n) = function(x) x + n;
add5 = adder(5);
n = 100;
echo(add5(1), adder(2)(3));
k = 7;
g = function(x) x * k;
echo(g(2));
