// expect: 2:1: error: unexpected token '42'
42;
cube();
