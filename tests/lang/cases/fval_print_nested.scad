make = function(n) function(x) function(y) x * y + n;
echo(make);
echo(make(1));
echo(make(1)(2));
echo(make(1)(2)(3));
