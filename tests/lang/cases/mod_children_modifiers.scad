module m() echo($children);
m() { *echo("disabled"); %echo("bg"); echo("plain"); }
m() *echo("only disabled");
