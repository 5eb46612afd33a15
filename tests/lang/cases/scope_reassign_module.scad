module m() {
  v = 1;
  echo(v);
  v = 2;
}
m();
