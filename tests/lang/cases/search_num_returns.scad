t = [["a", 1], ["b", 2], ["a", 3], ["a", 4]];
echo(search("a", t, 2), search(["a", "b"], t, 2), search(["a"], t, 0), search("aa", t, 1));
echo(search(3, [1, 3, 3, 3], 2), search([3, 9], [1, 3, 3], 0));
