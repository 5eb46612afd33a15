echo(concat(["a"], "bc", ["d", ["e"]]), concat([[1, 2]], [3], [[4]]));
