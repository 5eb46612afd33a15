// expect: 3:1: error: expected ';' before 'b'
a = 1
b = 2;
