function t(x) = echo(str("arg ", x)) x;
function twice(v) = [v, v];
echo(twice(t(1)));
