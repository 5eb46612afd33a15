module classify(x) {
  if (x < 0) echo(x, "negative");
  else if (x == 0) echo(x, "zero");
  else if (x < 10) echo(x, "small");
  else echo(x, "large");
}
for (v = [-5, 0, 3, 42]) classify(v);
