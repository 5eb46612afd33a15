function f(x) = assert(x > 0, str("bad x: ", x)) sqrt(x);
echo(f(4));
echo(f(-1));
echo("unreached");
