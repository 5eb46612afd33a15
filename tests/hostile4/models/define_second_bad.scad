// Run with -D y=2 -D 'x=1 + * 2' (expected.json "args"): the second -D is named, column 7 of
// its text.
echo(x, y);
cube(1);
