t = [["a", 1], ["b", 2], ["c", 3], ["a", 4]];
echo(search(["a", "c"], t), search(["a", "x"], t), search(["a"], t, 0), search([2, 4], t, 1, 1));
echo(search([1, 2], [1, 2, 3, 1]), search([[1, 2]], [[1, 2], [3, 4]]));
