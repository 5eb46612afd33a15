// expect: 2:10: error: expected function name before '('
function (x) = 1;
