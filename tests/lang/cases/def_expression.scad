// args: -D v=[1,2,3] -D f=2+3*4 -D b=true
echo(v, f, b, len(v));
