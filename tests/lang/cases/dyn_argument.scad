module m() echo($fn, $r);
m($fn = 12, $r = "r");
m();
