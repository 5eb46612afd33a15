// args: -D $fn=24
echo($fn);
module m() echo($fn);
m();
