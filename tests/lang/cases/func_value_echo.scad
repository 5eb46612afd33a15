f = function(x, y = 2) x * y + 1;
g = function() [1, "a"];
h = function(a) function(b) a - b;
echo(f, g, h);
echo(h(1));
echo([f]);
