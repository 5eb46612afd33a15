module show() {
  echo($children);
  children(1);
  children([0, 2]);
  children([1:2]);
}
show() { echo("c0"); echo("c1"); echo("c2"); }
