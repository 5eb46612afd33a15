// expect: 2:23: error: unexpected token 'else'
if (a) x(); else y(); else z();
