echo([for (i = [0:2]) i * 3][1], [each "xyz"][2], [for (i = [0:3]) i][5]);
