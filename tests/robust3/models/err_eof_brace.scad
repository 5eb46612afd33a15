// module body never closed
module m() {
  cube(1);
