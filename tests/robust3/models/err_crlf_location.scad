// error after CRLF lines: location must count lines right
a = 1;
b = 2;
cube(a + );
