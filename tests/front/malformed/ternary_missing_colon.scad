// expect: 2:10: error: expected ':' before ';'
a = b ? 1;
