for (i = []) echo("never");
for (i = [1:0:0]) echo("zero step", i);
echo("done");
