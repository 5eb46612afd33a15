// expect: 2:10: error: expected ']' before ';' (to close '[' at 2:5)
a = [1, 2;
