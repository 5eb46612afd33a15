function f(a,,b) = [a, b];
echo(f(1, 2));
