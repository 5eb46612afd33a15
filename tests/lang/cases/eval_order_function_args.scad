function f(a, b, c) = [a, b, c];
echo(f(echo("a") 1, echo("b") 2, echo("c") 3));
