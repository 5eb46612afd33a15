module tree(n) {
  echo(str("level ", n));
  if (n > 0) tree(n - 1);
}
tree(3);
