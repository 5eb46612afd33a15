// A range's number of values is OpenSCAD 2021.01's 32-bit count: the steps are nudged toward
// 2^32-1 and truncated to their low 32 bits, so longer ranges wrap around (equality compares
// begin, step and that count; iteration runs that many values).
echo([0:1:1e10] == [0:1:1e10 + 1], [0:1:1e10] == [0:1:1e10], [0:1:5e9] == [0:1:5e9 + 1]);
echo([0:1:4294967294] == [0:1:4294967295], [0:1:4294967295] == [0:1:4294967296]);
echo([0:1:4294967296] == [0:1:4294967297], [0:1:1e20] == [0:1:1e20 + 1e5]);
echo([0:1:1 / 0] == [0:1:1e10], [0:1e-10:1] == [0:1e-10:1.00000000001], [0:-1:-1e10] == [0:-1:-1e10 - 1]);
echo([for (i = [0:1:4294967296]) i]);
echo(len([for (i = [0:1:4294967298]) i]), [for (i = [0:1:1e20]) i], [for (i = [5:-2:-8589934591]) i]);
for (i = [0:1:4294967297]) echo(i);
echo([for (i = [0:1:1e10]) i]);
