let(a = 3, b = a + 1) {
  echo(a, b);
  let(a = 10) echo(a, b);
}
echo(is_undef(a));
