function f(a, b = 2, c = 3) = [a, b, c];
echo(f(1), f(1, 5), f(1, 5, 6), f(), f(c = 9), f(1, c = 0));
echo(f(undef, undef), f(1, b = undef));
