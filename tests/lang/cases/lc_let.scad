echo([for (i = [1:4]) let(sq = i * i, cu = sq * i) [sq, cu]]);
echo([let(a = 5) a, let(a = 1, b = 2) each [a, b]]);
