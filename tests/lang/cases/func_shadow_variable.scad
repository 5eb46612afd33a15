f = function(x) "variable";
function f(x) = "function";
echo(f(1));
