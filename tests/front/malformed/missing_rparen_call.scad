// expect: 2:15: error: expected ')' before ';' (to close '(' at 2:5)
cube([1, 2, 3];
