module m() {
  use <x.scad>
}
