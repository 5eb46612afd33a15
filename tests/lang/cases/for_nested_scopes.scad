for (i = [1:2]) {
  x = i * 2;
  for (j = [x:x + 1]) echo(i, x, j);
}
