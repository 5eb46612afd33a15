module show() {
  children(5);
  children(-1);
  children("a");
  echo("done");
}
show() { echo("c0"); }
