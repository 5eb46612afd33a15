y = 0;
for (i = [1:3]) {
  y = i * 10;
  echo(y);
}
echo(y);
