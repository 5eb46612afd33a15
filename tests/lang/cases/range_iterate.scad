for (i = [0:3]) echo(i);
for (i = [0:0.25:1]) echo(i);
echo([for (i = [10:-3:0]) i]);
