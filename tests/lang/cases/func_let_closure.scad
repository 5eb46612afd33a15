fs = [for (i = [1:3]) let(k = i * 10) function(x) x + k];
echo([for (f = fs) f(1)]);
