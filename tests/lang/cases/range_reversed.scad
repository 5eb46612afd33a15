echo([for (i = [3:0]) i]);
for (i = [2:0]) echo(i);
