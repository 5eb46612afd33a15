// args: -D s="a"
echo(s, len(s));
