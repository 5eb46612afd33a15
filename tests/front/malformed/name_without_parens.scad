// expect: 2:5: error: expected '=' or '(' before ';'
cube;
