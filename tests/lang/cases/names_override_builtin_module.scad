module cube(s) echo("my cube", s);
cube(3);
