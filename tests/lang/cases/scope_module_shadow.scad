a = 1;
module m() {
  b = a;
  a = 2;
  echo(b, a);
}
m();
