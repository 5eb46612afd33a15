// expect: 4:1: error: expected '}' before end of file (to close '{' at 2:12)
module m() {
  cube();
