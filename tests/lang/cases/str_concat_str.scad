echo(str("a", "b", 1, [1, "x"], undef, true, 2.5));
echo(str(), str(""), str([]), str([[]]));
echo(str("x", [1, [2, "y"]], "z"));
