echo("a" + "b");
echo("a" * 2);
