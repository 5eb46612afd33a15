// expect: 3:5: error: number '1e400' is out of range
x = 1;
y = 1e400;
echo(y);
