module m() {
  echo(v);
  v = 5;
}
m();
