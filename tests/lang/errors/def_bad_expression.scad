// args: -D x=[1,
echo("body");
