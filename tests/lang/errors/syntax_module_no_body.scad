echo("before");
module m()
