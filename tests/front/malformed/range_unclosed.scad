// expect: 2:15: error: expected ']' before ')' (to close '[' at 2:10)
for (i = [0:10) cube();
