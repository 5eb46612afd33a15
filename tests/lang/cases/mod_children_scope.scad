module m() {
  x = "module";
  children();
}
x = "caller";
m() echo(x);
