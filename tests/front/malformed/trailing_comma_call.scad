// expect: 2:12: error: trailing ',' in an argument list
echo(1, 2, );
