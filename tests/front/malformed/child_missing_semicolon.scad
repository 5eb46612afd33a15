// expect: 3:1: error: expected ';' before '}'
module m() { cube()
}
m();
