v = [1, 2, 3, 2, 1];
echo(search(2, v), search(2, v, 0), search(2, v, 1), search(9, v));
echo(search(1, [[1, "a"], [2, "b"], [1, "c"]], 0), search("b", [[1, "a"], [2, "b"]], 1, 1));
