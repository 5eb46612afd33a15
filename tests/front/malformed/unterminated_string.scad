// expect: 3:7: error: unterminated string
a = 1;
b = 2 "abc;
