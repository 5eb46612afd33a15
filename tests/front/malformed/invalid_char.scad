// expect: 2:7: error: invalid character '@'
a = 1 @ 2;
b = 3;
