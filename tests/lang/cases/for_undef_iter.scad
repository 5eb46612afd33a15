for (i = undef) echo("never");
for (i = 5) echo(i);
for (i = true) echo(i);
echo("done");
