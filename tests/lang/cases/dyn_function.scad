function f() = $x;
$x = "top";
module m() { $x = "module"; echo(f()); }
m();
echo(f());
echo(let($x = "let") f());
