echo([for (i = [1:3]) for (j = [1:i]) [i, j]]);
echo([for (i = [0:1], j = [0:1]) i * 2 + j]);
echo([for (i = [1:2]) [for (j = [1:2]) i * j]]);
