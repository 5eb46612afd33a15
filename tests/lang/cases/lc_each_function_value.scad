f = function(x) x;
echo([each f], [for (g = [f]) g(3)]);
