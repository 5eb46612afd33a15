// Builds a list of two million elements in a comprehension.
v = [for (i = [0:999999]) for (j = [0:1]) i];
echo(len(v));
