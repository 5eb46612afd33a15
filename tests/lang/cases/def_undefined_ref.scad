// args: -D y=nosuch
echo(y);
