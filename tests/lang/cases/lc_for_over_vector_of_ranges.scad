echo([for (r = [[0:1], [5:6]]) for (i = r) i]);
