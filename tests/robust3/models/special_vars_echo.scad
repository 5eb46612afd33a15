// Special variables and the printing of nan/inf/big/small numbers.
echo($t, $preview, $vpr, $vpt, $vpd, $fn, $fa, $fs, $children);
echo(0/0, 1/0, -1/0, 1e300*1e300, [0/0]);
echo(str(1/3), 1e-20, 123456789012, 0.1 + 0.2);
cube(1);
