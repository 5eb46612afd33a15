function flatten(l) = [for (a = l) for (b = a) b];
echo(flatten([[1, 2], [3], [], [4, [5]]]));
