t = [[0, 0], [1, 10], [2, 15], [5, 30]];
echo(lookup(0, t), lookup(0.5, t), lookup(1, t), lookup(3.5, t), lookup(-1, t), lookup(10, t));
echo(lookup(2, [[1, 1], [3, 5]]), lookup(1, [[2, 3]]));
