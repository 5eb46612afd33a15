// expect: 2:8: error: expected module name before '{'
module { cube(); }
