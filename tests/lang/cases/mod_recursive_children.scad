module nest(n) {
  echo(n, $children);
  if (n > 0) nest(n - 1) children();
  else children();
}
nest(2) echo("leaf");
