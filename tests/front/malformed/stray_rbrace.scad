// expect: 2:9: error: unexpected token '}'
cube(); }
sphere();
