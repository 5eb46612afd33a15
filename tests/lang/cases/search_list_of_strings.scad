echo(search("a", ["a", "b", "a"]), search(["b"], ["a", "b"]), search("ab", ["a", "b", "ab"]));
echo(search("abc", ["abc", "x"], 0));
