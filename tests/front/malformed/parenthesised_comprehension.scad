// expect: 2:7: error: a list comprehension cannot be put in parentheses here
echo([(for (i = [1:2]) i)]);
