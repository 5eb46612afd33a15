t = [["apple", 1], ["banana", 2], ["cherry", 3]];
echo(search("b", t), search("bc", t), search("b", t, 0), search("cab", t, 0));
echo(search("banana", t, 1, 0), search(["banana"], t));
