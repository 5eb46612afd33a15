echo(concat([1], [2, 3], 4, "ab"), concat(), concat([]), concat([[1]], [[2]]), concat(1, 2));
echo(concat([1, 2], undef, [0:2]), concat("a", "b"), concat([], [], []));
