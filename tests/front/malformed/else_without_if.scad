// expect: 3:1: error: unexpected token 'else'
cube();
else sphere();
