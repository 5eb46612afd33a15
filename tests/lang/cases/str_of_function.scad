f = function(x) x + 1;
echo(str(f));
echo(str("f=", f));
