// args: -D x=5 -D s="override"
x = 1;
s = "file";
echo(x, s);
