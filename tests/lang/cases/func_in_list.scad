fs = [function(x) x + 1, function(x) x * 2];
echo([for (f = fs) f(10)], fs[1](4));
