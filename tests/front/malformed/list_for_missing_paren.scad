// expect: 2:10: error: expected '(' before 'i'
a = [for i = [0:3]) i];
