// expect: 2:9: error: expected '(' before 'x'
a = [if x 1];
