echo(nosuch(1));
x = undefined_fn() + 1;
echo(x);
