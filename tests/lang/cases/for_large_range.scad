for (i = [0:10000]) cube();
echo("after large");
for (i = [0:9999]) if (i == 9999) echo("last", i);
