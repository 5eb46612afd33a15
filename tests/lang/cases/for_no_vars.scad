for () echo("body");
