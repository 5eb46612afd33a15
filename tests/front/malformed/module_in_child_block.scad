// expect: 2:11: error: module definitions are not allowed inside a module instantiation
union() { module m() {} cube(); }
