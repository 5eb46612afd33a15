module m(a, b) echo(a, b);
m(echo("first") 1, echo("second") 2);
