x = 1;
if (true) {
  x = 2;
  echo(x);
}
echo(x);
