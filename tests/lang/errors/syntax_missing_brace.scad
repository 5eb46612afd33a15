module m() {
  cube();
m();
