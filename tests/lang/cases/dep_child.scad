module m() child(0);
m() echo("via child");
