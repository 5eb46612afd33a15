module m() {
  echo(zz);
  unknown_child();
}
m();
