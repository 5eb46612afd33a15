// expect: 2:4: error: expected '(' before '='
if = 3;
