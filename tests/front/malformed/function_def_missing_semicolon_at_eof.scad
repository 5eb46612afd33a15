// expect: 2:17: error: expected ';' before end of file
function f() = 1