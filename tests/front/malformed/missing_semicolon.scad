// expect: 2:6: error: expected ';' before 'b'
a = 1
b = 2;
