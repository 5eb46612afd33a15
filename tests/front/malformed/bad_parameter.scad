// expect: 2:10: error: expected ')' before '1' (to close '(' at 2:9)
module m(1) {}
