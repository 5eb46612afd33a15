// Each list is within kMaxVectorElements, but a thousand distinct copies of a 999,999-element
// list held 32 GB.
big = [for (i = [0:999998]) i];
x = [for (i = [0:999]) concat(big, i)];
echo(len(x));
cube(1);
