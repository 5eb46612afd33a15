// Two 2000 x 2000 matrices (within kMaxVectorElements; 4000 x 4000 took 4 min to multiply).
m = [for (i = [0:1999]) [for (j = [0:1999]) i + j]];
p = m * m;
echo(p[1][1]);
