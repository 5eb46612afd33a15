echo(sin("a"), sqrt([4]), max("a", 1), norm("x"), cross(1, 2), lookup("k", 5), len(3));
echo(search(undef, undef), rands("a", "b", "c"), chr([[[-1]]]), concat(undef));
