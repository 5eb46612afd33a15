x = 1;
function f() = x;
echo(f());
x = 2;
