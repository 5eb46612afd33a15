module setter() {
  $v = "from module";
  children();
}
setter() echo($v);
