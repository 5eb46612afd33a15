echo([for (i = [1:2]) (if (i > 1) i)], [for (i = [1:2]) (i)], [for (i = [1:2]) (for (j = [0:i]) j)]);
