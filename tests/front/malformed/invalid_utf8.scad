// expect: 2:5: error: invalid byte 0xFF (not UTF-8)
a = ÿ;
