function trace(x) = echo(str("trace ", x)) x;
echo(trace(1) + trace(2));
