// expect: 5:8: error: expected expression before ';'
// expect: 7:15: error: expected ')' before ';' (to close '(' at 7:5)
// expect: 10:1: error: expected ';' before 'd'
// expect: 11:1: error: unexpected token ')'
a = 1 +;
b = 2;
cube([1, 2, 3];
sphere(b);
c = 3
d = 4;
) e = 5;
f = 6;
