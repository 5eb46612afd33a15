// A C-style list comprehension loop that never ends.
echo(len([for (i = 0; true; i = i + 1) i]));
