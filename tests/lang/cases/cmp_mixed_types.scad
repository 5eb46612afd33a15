echo(1 == "1", 1 == true, [1] == 1, "a" == ["a"], undef == false);
echo(1 < "2");
echo("a" > 1, true < 2, [1] < 2);
