sin = 5;
echo(sin, sin(30));
module f() echo("module f");
function f() = "function f";
f = "variable f";
f();
echo(f(), f);
