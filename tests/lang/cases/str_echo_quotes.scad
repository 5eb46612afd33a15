echo("plain", ["in", "vec"], [["nested"]], "with \"quote\"");
echo(str(["q\"x"]));
