// expect: 2:3: error: expected a module instantiation after the modifier before ';'
# ;
