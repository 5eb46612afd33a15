// expect: 3:1: error: expected ')' before end of file (to close '(' at 2:5)
echo(1, 2
