echo(undef ? "t" : "f", !undef, undef && true, undef || true);
if (undef) echo("no"); else echo("else");
