echo(sin(x = 30), norm(v = [3, 4]), max(a = 1, b = 2), str(s = "x"), len(v = [1]));
