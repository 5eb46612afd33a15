// 10^12 list-comprehension iterations that build nothing (no memory limit applies).
x = [for (i = [0:999]) for (j = [0:999]) for (k = [0:999]) for (l = [0:999]) if (i < 0) 1];
cube(1);
