// args: -D y=x+1
x = 10;
echo(x, y);
