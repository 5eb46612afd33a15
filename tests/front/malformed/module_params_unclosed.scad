// expect: 2:14: error: expected ')' before '{' (to close '(' at 2:9)
module m(a=1 { cube(); }
