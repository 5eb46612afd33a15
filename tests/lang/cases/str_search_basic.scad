echo(search("a", "banana"));
echo(search("an", "banana"));
echo(search("a", "banana", 0));
echo(search("x", "banana"));
