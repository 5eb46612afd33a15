// expect: 2:15: error: expected '=' before 'x'
function f(x) x;
