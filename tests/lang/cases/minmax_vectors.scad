echo(min([3, 1, 2]), max([3, 1, 2]), min([5]), max([[1, 2], [1, 3]]), min(["b", "a"]));
echo(min([]), max([]), max(1, [2]), min([1], [2]));
echo(min(), max());
