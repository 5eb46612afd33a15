function transpose(m) = [for (j = [0:len(m[0]) - 1]) [for (i = [0:len(m) - 1]) m[i][j]]];
m = [[1, 2, 3], [4, 5, 6]];
echo(transpose(m), transpose(transpose(m)) == m, m * transpose(m));
