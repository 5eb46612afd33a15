if (true) {
  echo(v);
  v = "late";
}
