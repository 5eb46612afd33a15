function f(x = $d) = x;
$d = 9;
echo(f(), f(1));
