// expect: 3:10: error: expected '}' before end of file (to close '{' at 2:12)
module m() {
  cube();
