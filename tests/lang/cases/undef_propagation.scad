x = undef;
y = x + 1;
z = [y, x];
echo(x, y, z, z[0] == undef, len(z));
