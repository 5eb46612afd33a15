function join(v, sep = "") = len(v) == 0 ? "" : str(v[0], len(v) > 1 ? sep : "", join([for (i = [1:1:len(v) - 1]) v[i]], sep));
echo(join(["a", "b", "c"], "-"));
