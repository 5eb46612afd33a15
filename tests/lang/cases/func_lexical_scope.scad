y = 1;
function f() = y;
module m() {
  y = 2;
  echo(f());
}
m();
