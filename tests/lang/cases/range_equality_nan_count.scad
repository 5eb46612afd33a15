// Range equality is OpenSCAD 2021.01's: two empty ranges are equal (a NaN part or a step
// pointing away), otherwise begin, step and the number of values must agree. BOSL2's
// typeof([0:NAN:INF]) relies on x != x being false for such a range.
NAN = acos(2);
INF = 1 / 0;
r = [0:NAN:INF];
echo(r == r, r != r, [0:0 / 0:1] == [0:0 / 0:1], [0 / 0:1:2] == [0 / 0:1:2], [0:1:0 / 0] != [0:1:0 / 0]);
echo([0:1:3] == [0:1:3.5], [0:2:4] == [0:2:5], [1:1:1] == [1:5:1], [0:1:3] == [0:1:4], [0:1:2] == [0:2:2]);
echo([0:-1:-2] == [0:-1:-2.5], [0:0:1] == [0:0:5], [0:0:1] == [1:0:5], [1:2] == [1:2], [1:2] != [1:3]);
echo([[0:0 / 0:1]] == [[0:0 / 0:1]], [1, [0:1:3]] == [1, [0:1:3.2]], search([[0:1:3]], [[0:1:3.5]]));
echo(r != r ? "nan" : "not nan");
