// expect: 2:8: error: expected ']' before ';' (to close '[' at 2:6)
a = v[1;
