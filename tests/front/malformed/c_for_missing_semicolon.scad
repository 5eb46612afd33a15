// expect: 2:24: error: expected ';' before 'i'
a = [for (i = 0; i < 3 i = i + 1) i];
