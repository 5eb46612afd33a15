// error-line: 6
// OpenSCAD reports a line past the end; bspcsg may report the end of the file (line 6).
module m() {
  cube();
m();
