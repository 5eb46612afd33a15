function qs(v) = len(v) <= 1 ? v : let(p = v[floor(len(v) / 2)])
  concat(qs([for (x = v) if (x < p) x]), [for (x = v) if (x == p) x], qs([for (x = v) if (x > p) x]));
echo(qs([5, 3, 8, 1, 9, 2, 7, 3]));
