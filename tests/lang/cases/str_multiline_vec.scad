v = ["one",
  "two", "three"];
echo(v, len(v[2]));
