function f() = $k * 2;
echo(f($k = 21));
$k = 1;
echo(f(), f($k = 5));
