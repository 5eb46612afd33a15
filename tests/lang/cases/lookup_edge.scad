echo(lookup(1, []), lookup("a", [[1, 2]]), lookup(1, [[1, "x"]]), lookup(1, 5));
echo(lookup(1.5, [[2, 20], [1, 10]]), lookup(0/0, [[0, 1], [1, 2]]));
