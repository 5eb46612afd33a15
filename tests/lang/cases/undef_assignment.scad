x = undef;
echo(x, is_undef(x), x == undef);
y = x;
echo(y);
