for () echo("body");
echo("after");
