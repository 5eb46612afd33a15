function sin(x) = "my sin";
echo(sin(30), cos(60));
