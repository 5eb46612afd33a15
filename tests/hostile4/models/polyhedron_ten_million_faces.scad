// 10^7 faces of 10^7 points: the lists alone pass kMaxValueBytes (5 s, 1.9 GB), before any
// geometry is built.
N = 1000; M = 10000;
polyhedron([for (k = [0:N - 1]) for (i = [0:M - 1]) [i, k, (i * k) % 3]],
           [for (k = [0:N - 1]) for (i = [0:M - 3]) [k * M + i, k * M + i + 1, k * M + i + 2]]);
